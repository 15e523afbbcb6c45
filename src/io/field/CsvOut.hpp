#pragma once
// Private to io/field: RFC 4180 output (quoted only when needed, CRLF record ends, shortest
// round-trip numbers, NaN as an empty field) into a temporary file renamed at the end.

#include "strata/util/AtomicFile.hpp"

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace strata::io::detail {

/// One CSV file being written; commit() makes it appear under its name.
class CsvOut {
  public:
    /// Open a temporary file beside `path` (IoError if that folder is not writable).
    explicit CsvOut(const std::filesystem::path& path);
    /// Append a text field, quoted if it holds ',', '"', CR or LF or starts or ends with blanks.
    void text(std::string_view value);
    /// Append a number field (empty for NaN).
    void number(double value);
    /// End the record.
    void endRecord();
    /// A header record from comma-separated names (none of which needs quoting).
    void header(std::string_view names);
    /// Flush, check and rename onto the target (IoError on failure).
    void commit();

  private:
    void separate();
    AtomicFile m_file;
    std::ofstream m_out;
    bool m_first = true;
    std::string m_buffer;
};

} // namespace strata::io::detail
