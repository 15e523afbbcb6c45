#pragma once
/// @file AtomicFile.hpp
/// @brief Write-to-temporary-then-rename, so a failed writer never leaves a half-written target.

#include <filesystem>
#include <string>

namespace strata {

/// A temporary path beside a target file; commit() renames it onto the target, the destructor
/// removes it if commit() was never called (so an exception leaves the old target untouched).
class AtomicFile {
  public:
    /// Reserve a unique temporary name in the target's folder (throws IoError if not writable).
    explicit AtomicFile(std::filesystem::path target);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    /// The temporary file to write to.
    const std::filesystem::path& tempPath() const { return m_temp; }
    /// The final file name.
    const std::filesystem::path& target() const { return m_target; }
    /// Atomically replace the target with the temporary file (throws IoError on failure).
    void commit();

  private:
    std::filesystem::path m_target;
    std::filesystem::path m_temp;
    bool m_committed = false;
};

} // namespace strata
