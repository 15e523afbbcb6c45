#pragma once
// Streaming reader of point CSV files with a header naming the x, y, z columns.

#include "ColumnsOption.hpp"

#include "strata/core/StackGrid.hpp"
#include "strata/util/CsvReader.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace strata::cli {

/// One point and the text it was written as (echoed in the output).
struct CsvPoint {
    Point3 p;            ///< parsed coordinates
    std::string xyzText; ///< the x,y,z fields as written (a decimal comma as '.'), joined by ','
};

/// Reads x,y,z points in batches with the shared CSV reader (',' ';' or tab, quotes, CRLF,
/// byte-order mark, decimal commas with ';'); columns found by the header (any order, extra
/// columns ignored, names case-insensitive), named x, y, z unless `columns` (keys x, y, z)
/// names them. Errors are ParseError "<file>:<line>[:<column>]: <problem>".
class PointsCsvReader {
  public:
    /// Open the file and read its header.
    explicit PointsCsvReader(const std::filesystem::path& path, const ColumnMap& columns = {});
    /// Read up to `max` points into `batch` (cleared first); false at the end of the file.
    bool next(std::vector<CsvPoint>& batch, std::size_t max);

  private:
    CsvReader m_reader;
    CsvRecord m_record;
    std::size_t m_columns = 0;
    std::size_t m_col[3] = {0, 0, 0}; // header column of x, y, z
};

/// Quote a CSV field if it holds a comma, quote or newline.
std::string csvField(const std::string& s);

} // namespace strata::cli
