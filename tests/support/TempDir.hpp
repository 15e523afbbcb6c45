#pragma once
// A fresh temporary folder per test, removed at the end.

#include <filesystem>
#include <string>

namespace strata::test {

/// Creates a unique folder under $STRATA_TEST_TMP (or the system temp dir); removes it on exit.
class TempDir {
  public:
    /// Make a folder whose name starts with `tag`.
    explicit TempDir(const std::string& tag);
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    /// The folder.
    const std::filesystem::path& path() const { return m_path; }
    /// A path inside the folder.
    std::filesystem::path operator/(const std::string& name) const { return m_path / name; }

  private:
    std::filesystem::path m_path;
};

/// Read a whole file as bytes (throws std::runtime_error if unreadable).
std::string readFile(const std::filesystem::path& path);
/// Write bytes to a file (throws std::runtime_error on failure).
void writeFile(const std::filesystem::path& path, const std::string& bytes);

} // namespace strata::test
