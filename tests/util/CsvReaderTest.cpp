// The one CSV reader: RFC 4180 quoting, line ends, byte-order mark, separators, decimal
// commas, file:line:column errors and the record size bound.

#include "strata/util/CsvReader.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace strata;

namespace {

std::vector<CsvRecord> readAll(CsvReader& reader) {
    std::vector<CsvRecord> out;
    CsvRecord r;
    while (reader.next(r))
        out.push_back(r);
    return out;
}

std::vector<CsvRecord> readText(const std::string& text, CsvReaderOptions o = {}) {
    CsvReader reader("t.csv", text, o);
    return readAll(reader);
}

std::string errorOf(const std::string& text, CsvReaderOptions o = {}) {
    try {
        readText(text, o);
    } catch (const ParseError& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(CsvReaderTest, quotedFieldsHoldSeparatorsQuotesAndLineBreaks) {
    auto r = readText("id,remark,z\n\"A,1\",\"says \"\"hi\"\"\nand more\",3\nB,x,4\n");
    ASSERT_EQ(r.size(), 3u);
    EXPECT_EQ(r[1].fields, (std::vector<std::string>{"A,1", "says \"hi\"\nand more", "3"}));
    EXPECT_EQ(r[1].line, 2u);
    EXPECT_EQ(r[2].line, 4u); // the record after a two-line record starts on line 4
    EXPECT_EQ(r[1].lines[2], 3u);
    EXPECT_EQ(r[1].columns[1], 7u);
}

TEST(CsvReaderTest, crlfAndLfAndByteOrderMarkGiveTheSameRecords) {
    auto lf = readText("x,y,z\n1,2,3\n");
    auto crlf = readText("\xEF\xBB\xBFx,y,z\r\n1,2,3\r\n");
    ASSERT_EQ(crlf.size(), 2u);
    EXPECT_EQ(crlf[0].fields, lf[0].fields);
    EXPECT_EQ(crlf[1].fields, lf[1].fields);
    EXPECT_EQ(crlf[0].columns[0], 1u);
    // CRLF inside quotes reads as LF.
    EXPECT_EQ(readText("a\r\n\"1\r\n2\"\r\n")[1].fields[0], "1\n2");
}

TEST(CsvReaderTest, separatorDetectedFromTheHeader) {
    CsvReader semi("s.csv", "\n\nx;y;\"a,b\"\n1,5;2;3\n");
    auto r = readAll(semi);
    EXPECT_EQ(semi.delimiter(), ';');
    EXPECT_TRUE(semi.decimalComma());
    EXPECT_EQ(r[0].fields, (std::vector<std::string>{"x", "y", "a,b"}));
    EXPECT_EQ(r[0].line, 3u);
    EXPECT_EQ(parseCsvNumber(r[1].fields[0], semi.decimalComma()), 1.5);
    CsvReader tab("t.tsv", "x\ty\tz\n 1 \t2\t3\n");
    auto t = readAll(tab);
    EXPECT_EQ(tab.delimiter(), '\t');
    EXPECT_EQ(t[1].fields, (std::vector<std::string>{"1", "2", "3"}));
    CsvReader comma("c.csv", "x,y\n1,2\n");
    readAll(comma);
    EXPECT_EQ(comma.delimiter(), ',');
    EXPECT_FALSE(comma.decimalComma());
}

TEST(CsvReaderTest, blankRecordsAreSkippedAndFieldsTrimmed) {
    auto r = readText("a;b\n;;\n  \n x ; \" y \" \n");
    ASSERT_EQ(r.size(), 2u);
    EXPECT_EQ(r[1].fields, (std::vector<std::string>{"x", " y "}));
    EXPECT_EQ(r[1].line, 4u);
    EXPECT_EQ(r[1].columns[0], 2u);
    EXPECT_TRUE(r[1].quoted[1]);
}

TEST(CsvReaderTest, decimalCommaOnlyWhereAsked) {
    EXPECT_EQ(parseCsvNumber("12,5", true), 12.5);
    EXPECT_FALSE(parseCsvNumber("12,5", false));
    EXPECT_FALSE(parseCsvNumber("1,2,5", true));
    EXPECT_EQ(parseCsvNumber(" +3e2 "), 300.0);
    EXPECT_FALSE(parseCsvNumber("nan"));
    EXPECT_FALSE(parseCsvNumber(""));
}

TEST(CsvReaderTest, unclosedQuoteIsReportedAtTheOpeningQuote) {
    EXPECT_EQ(errorOf("a,b\n1,\"never closed\n2,3\n"),
              "t.csv:2:3: the quoted field opened here is never closed (no closing double "
              "quote before the end of the file)");
}

TEST(CsvReaderTest, recordBoundStopsARunawayQuoteEarly) {
    CsvReaderOptions o;
    o.maxRecordBytes = 64;
    std::string big = "a,b\n1,\"open\n";
    for (int k = 0; k < 1000; ++k)
        big += "2,3\n";
    EXPECT_EQ(errorOf(big, o), "t.csv:2:3: the quoted field opened here runs past 64 bytes "
                               "without a closing double quote; close the quote");
    EXPECT_EQ(errorOf("a\n" + std::string(100, 'x') + "\n", o),
              "t.csv:2:1: a record longer than 64 bytes");
}

TEST(CsvReaderTest, streamsAFileAndNamesItInErrors) {
    auto path = std::filesystem::temp_directory_path() / "strata_csvreader_test.csv";
    { std::ofstream(path, std::ios::binary) << "x,y\r\n1,\"2\r\n"; }
    CsvReader reader(path);
    CsvRecord r;
    ASSERT_TRUE(reader.next(r));
    try {
        reader.next(r);
        FAIL() << "no error";
    } catch (const ParseError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path.string() + ":2:3: ", 0), 0u) << e.what();
    }
    std::filesystem::remove(path);
    EXPECT_THROW(CsvReader{path}, IoError);
}

TEST(CsvReaderTest, fieldLocationsAreSourceLocations) {
    CsvReader reader("t.csv", "a,b\n1,\"x\ny\",3\n", {});
    CsvRecord header, row;
    ASSERT_TRUE(reader.next(header));
    ASSERT_TRUE(reader.next(row));
    EXPECT_EQ(reader.location(row, 0), (SourceLocation{"t.csv", 2, 1}));
    EXPECT_EQ(reader.location(row, 2), (SourceLocation{"t.csv", 3, 4}));
    EXPECT_EQ(reader.location(row, 9), (SourceLocation{"t.csv", 2, 0})); // past the end: its line
    EXPECT_EQ(reader.where(row, 2), "t.csv:3:4");
    EXPECT_EQ(reader.where(5), "t.csv:5");
}

namespace {

/// UTF-16 bytes of ASCII text, little or big endian, after the byte-order mark `bom`.
std::string utf16(const std::string& ascii, bool bigEndian, const std::string& bom) {
    std::string out = bom;
    for (char c : ascii) {
        out += bigEndian ? '\0' : c;
        out += bigEndian ? c : '\0';
    }
    return out;
}

std::vector<std::vector<std::string>> fieldsOf(const std::vector<CsvRecord>& records) {
    std::vector<std::vector<std::string>> out;
    for (const auto& r : records) out.push_back(r.fields);
    return out;
}

} // namespace

TEST(CsvReaderTest, utf16TextWithOrWithoutByteOrderMarkReadsAsUtf8) {
    // Excel's "Unicode text" export: UTF-16 little endian with a mark, tab separated.
    const std::string text = "id\tx\tunit\r\nB1\t12,5\tklei\r\n";
    const auto expected = fieldsOf(readText("id\tx\tunit\nB1\t12,5\tklei\n"));
    for (bool be : {false, true})
        for (const std::string& bom : {std::string(be ? "\xFE\xFF" : "\xFF\xFE"), std::string()}) {
            SCOPED_TRACE(std::string(be ? "big" : "little") + " endian, " +
                         (bom.empty() ? "no mark" : "mark"));
            EXPECT_EQ(fieldsOf(readText(utf16(text, be, bom))), expected);
        }
    // Beyond ASCII: "é" (U+00E9) and a character outside the BMP (U+1F30D, a surrogate pair).
    const std::string wide("\xFF\xFE" "a\0,\0\xE9\0\n\0" "\x3C\xD8\x0D\xDF", 14);
    const auto rows = readText(wide);
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[0].fields[1], "\xC3\xA9");
    EXPECT_EQ(rows[1].fields[0], "\xF0\x9F\x8C\x8D");
    // A file, as users give them.
    auto path = std::filesystem::temp_directory_path() / "strata_csvreader_utf16.csv";
    { std::ofstream(path, std::ios::binary) << utf16(text, false, "\xFF\xFE"); }
    CsvReader reader(path);
    EXPECT_EQ(fieldsOf(readAll(reader)), expected);
    std::filesystem::remove(path);
}

TEST(CsvReaderTest, brokenUtf16IsAnErrorAtItsByte) {
    // A high surrogate with nothing after it, at byte 6 of the file.
    const auto m = errorOf(std::string("\xFF\xFEi\0d\0\0\xD8", 8));
    EXPECT_EQ(m, "t.csv: byte 6 is not valid UTF-16 (the file ends inside a character)");
}

TEST(CsvReaderTest, workbooksAndBinaryDataAreRefusedNamingWhatTheyLookLike) {
    EXPECT_NE(errorOf(std::string("PK\x03\x04\x14\0\x06\0", 8))
                  .find("t.csv: the file is a ZIP archive (an Excel .xlsx or OpenDocument .ods "
                        "workbook?), not delimited text; save the table as CSV (UTF-8)"),
              std::string::npos);
    EXPECT_NE(errorOf(std::string("\xD0\xCF\x11\xE0\xA1\xB1\x1A\xE1\0\0", 10))
                  .find("an Excel 97-2003 .xls workbook?"),
              std::string::npos);
    EXPECT_NE(errorOf(std::string("id,x\n1,\0\x01\x02", 10)).find("a NUL byte at byte 7"),
              std::string::npos);
    // Through a file too: refused when opened, before any record.
    auto path = std::filesystem::temp_directory_path() / "strata_csvreader_zip.csv";
    { std::ofstream(path, std::ios::binary) << std::string("PK\x03\x04rest", 8); }
    try {
        CsvReader reader(path);
        FAIL() << "no error";
    } catch (const ParseError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path.string() + ": the file is a ZIP archive", 0),
                  0u)
            << e.what();
    }
    std::filesystem::remove(path);
}
