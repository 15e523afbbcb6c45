// libFuzzer target of the CSV reader (records in memory) and of the borehole CSV reader (the
// same bytes as a combined collar + interval table, written to one temporary file of this
// process): a set or a strata::Error, never a crash, a hang, a leak or another exception.

#include "strata/io/borehole/BoreholeRead.hpp"
#include "strata/util/CsvReader.hpp"
#include "strata/util/Error.hpp"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    try {
        strata::CsvReaderOptions small;
        small.maxRecordBytes = 4096; // reach the record bound with small inputs too
        strata::CsvReader reader("fuzz.csv", bytes, small);
        strata::CsvRecord record;
        while (reader.next(record))
            if (record.fields.size() != record.columns.size())
                __builtin_trap(); // every field has a position
    } catch (const strata::Error&) {
    }
    static const std::filesystem::path path =
        std::filesystem::temp_directory_path() /
        ("strata_csv_fuzz_" + std::to_string(getpid()) + ".csv");
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out << bytes;
    }
    strata::io::BoreholeReadOptions options;
    options.format = strata::io::BoreholeFormat::Csv;
    try {
        (void)strata::io::readBoreholes(path, options);
    } catch (const strata::Error&) {
        // Refusing bad input is the expected outcome.
    }
    return 0;
}
