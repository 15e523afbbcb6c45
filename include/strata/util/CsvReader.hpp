#pragma once
/// @file CsvReader.hpp
/// @brief The one reader of delimited text (CSV, AGS): RFC 4180 records streamed from a file.
///
/// What it accepts, so every table reader behaves the same:
/// - quoted fields holding separators, "" for a quote and line breaks (a record then spans
///   lines; CRLF inside quotes is kept as LF);
/// - LF and CRLF line ends (every unquoted CR is dropped), a UTF-8 byte-order mark;
/// - UTF-16 text (Excel's "Unicode text" export), little or big endian, with a byte-order
///   mark or without one (told by its zero bytes), converted to UTF-8 as it is read (lines
///   and columns then count the UTF-8 bytes); a workbook (.xlsx / .ods ZIP, .xls OLE2) or
///   other binary data (a NUL byte in the first 4 KB) is refused naming what it looks like;
/// - ',', ';' or tab as the separator, given or detected from the first non-blank line;
///   with ';' numbers may use a decimal comma (see parseCsvNumber);
/// - unquoted fields are trimmed of blanks; text after a closing quote is kept, blanks not;
/// - records whose fields are all empty and unquoted (blank lines, ";;;;") are skipped.
/// Errors are ParseError "<file>:<line>:<column>: ..." (columns count bytes from 1). A single
/// record is bounded (maxRecordBytes), so a quote never closed in a big file is reported at
/// the opening quote instead of reading the rest of the file into one field.

#include "strata/util/SourceLocation.hpp"

#include <cstddef>
#include <filesystem>
#include <istream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace strata {

/// One record (row) of a delimited file.
struct CsvRecord {
    std::size_t line = 0;             ///< 1-based line of the record's first character
    std::vector<std::string> fields;  ///< the fields, unquoted; unquoted ones trimmed
    std::vector<std::size_t> lines;   ///< 1-based line of each field's first character
    std::vector<std::size_t> columns; ///< 1-based byte column of each field's first character
    std::vector<bool> quoted;         ///< true for a field written in double quotes
};

/// How a CsvReader splits its input.
struct CsvReaderOptions {
    /// The separator (usually ',', ';' or '\t'; any byte but '"', CR and LF); '\0' = detect
    /// ',', ';' or '\t' from the first non-blank line.
    char delimiter = '\0';
    /// Longest record accepted (bytes); a longer one is a ParseError at its start, or at the
    /// opening quote of the field that runs on.
    std::size_t maxRecordBytes = std::size_t(1) << 20;
};

/// Streams the records of a delimited file (or of text in memory) one at a time.
class CsvReader {
  public:
    /// Open a file; IoError naming it if it is missing, a directory or unreadable.
    explicit CsvReader(const std::filesystem::path& path, CsvReaderOptions options = {});
    /// Read `text` as if it were a file called `name` (for messages).
    CsvReader(std::string name, std::string text, CsvReaderOptions options = {});
    ~CsvReader();
    CsvReader(const CsvReader&) = delete;
    CsvReader& operator=(const CsvReader&) = delete;

    /// Read the next non-blank record into `record`; false at the end of the input.
    bool next(CsvRecord& record);

    /// The separator in use (detected once the first record is read).
    char delimiter() const { return m_delimiter; }
    /// True when numbers may use a decimal comma (the separator is ';').
    bool decimalComma() const { return m_delimiter == ';'; }
    /// The file name used in messages.
    const std::string& name() const { return m_name; }
    /// The place of line `line` (and column `column`, 0 = none) of the file.
    SourceLocation location(std::size_t line, std::size_t column = 0) const;
    /// The place of field `index` of `record` (its line when out of range).
    SourceLocation location(const CsvRecord& record, std::size_t index) const;
    /// "<name>:<line>" for messages.
    std::string where(std::size_t line) const;
    /// "<name>:<line>:<column>" for messages.
    std::string where(std::size_t line, std::size_t column) const;
    /// "<name>:<line>:<column>" of field `index` of `record` (its line when out of range).
    std::string where(const CsvRecord& record, std::size_t index) const;

  private:
    void useText(std::string text);
    int get();
    int peek();
    void detectDelimiter();
    bool readRecord(CsvRecord& record);

    std::string m_name;
    std::unique_ptr<std::istream> m_in;
    std::streambuf* m_buf = nullptr;
    CsvReaderOptions m_options;
    char m_delimiter = ',';
    bool m_started = false;
    std::string m_pending; // bytes read ahead to detect the separator, parsed before m_buf
    std::size_t m_pendingPos = 0;
    std::size_t m_line = 1, m_column = 1; // position of the next byte
};

/// The separator a header line most likely uses: ',', ';' or '\t' (',' on a tie); quoted
/// text is not counted.
char detectCsvDelimiter(std::string_view header);

/// A finite number in C-locale notation (leading '+' allowed, blanks trimmed); with
/// `decimalComma` a single ',' (and no '.') is the decimal point. Nothing for anything else.
std::optional<double> parseCsvNumber(std::string_view text, bool decimalComma = false);

/// The header names joined by ", " (for "the file's columns are ..." messages).
std::string joinCsvNames(const std::vector<std::string>& names);

} // namespace strata
