#pragma once
/// @file AtomicFile.hpp
/// @brief Write-to-temporary-then-rename, so a failed writer never leaves a half-written target.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace strata {

/// A temporary path beside a target file; commit() renames it onto the target, the destructor
/// removes it if commit() was never called (so an exception leaves the old target untouched).
/// The temporary is named `.NAME.tmpPID_N`; a writer killed outright (SIGKILL, power loss)
/// cannot remove its own, so the next AtomicFile of the same target removes those whose
/// process no longer exists.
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

    /// The process id in `name` if it is a temporary of `target` (`.NAME.tmpPID_N`), else none.
    static std::optional<long> temporaryOwner(const std::filesystem::path& target,
                                              const std::string& name);
    /// Remove the temporaries of `target` left by processes that no longer exist; returns how
    /// many were removed (errors are ignored: cleaning up must never fail a write).
    static std::size_t removeStaleTemporaries(const std::filesystem::path& target);

  private:
    std::filesystem::path m_target;
    std::filesystem::path m_temp;
    bool m_committed = false;
};

} // namespace strata
