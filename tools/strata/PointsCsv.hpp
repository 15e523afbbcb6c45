#pragma once
// Streaming reader of point CSV files with a header naming the columns x, y, z.

#include "strata/core/StackGrid.hpp"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace strata::cli {

/// One point and the text it was written as (echoed unchanged in the output).
struct CsvPoint {
    Point3 p;            ///< parsed coordinates
    std::string xyzText; ///< the x,y,z fields as written, joined by commas
};

/// Reads x,y,z points in batches; columns found by the header (any order, extra columns
/// ignored, names case-insensitive). Errors are ParseError "<file>:<line>: <problem>".
class PointsCsvReader {
  public:
    /// Open the file and read its header.
    explicit PointsCsvReader(const std::filesystem::path& path);
    /// Read up to `max` points into `batch` (cleared first); false at the end of the file.
    bool next(std::vector<CsvPoint>& batch, std::size_t max);

  private:
    std::filesystem::path m_path;
    std::ifstream m_in;
    std::size_t m_line = 0;
    std::size_t m_columns = 0;
    std::size_t m_x = 0, m_y = 0, m_z = 0;
};

/// Quote a CSV field if it holds a comma, quote or newline.
std::string csvField(const std::string& s);

} // namespace strata::cli
