#pragma once
// A crash inside a third-party decoder (libhdf5, libnetcdf, libxml2, GDAL) on a damaged input
// must not end the CLI silently with a signal: while an input file is read, SIGSEGV, SIGBUS
// and SIGFPE print one error line naming the file and the library, then exit 1. Only the CLI
// does this (a library must not take over a program's signals). Sanitizer builds leave the
// signals to the sanitizer, whose report is worth more.

#include <filesystem>
#include <functional>
#include <string>

namespace strata::cli {

/// Name the running subcommand in crash messages ("strata <command>: error: ...").
void setCrashCommand(const std::string& command);

/// True if this build installs the handlers (false under AddressSanitizer and friends).
bool crashGuardsActive();

/// While alive, a crash prints `strata <command>: error: FILE: reading failed inside <library>
/// (the file is probably damaged)` with async-signal-safe calls only and exits 1. Guards nest:
/// the innermost file is named; the handlers before the outermost are restored at its end.
class ReadCrashGuard {
  public:
    /// Install the handlers (if not yet) and name `file` in their message.
    explicit ReadCrashGuard(const std::filesystem::path& file);
    ~ReadCrashGuard();
    ReadCrashGuard(const ReadCrashGuard&) = delete;
    ReadCrashGuard& operator=(const ReadCrashGuard&) = delete;

  private:
    std::string m_previousFile; // the enclosing guard's file, restored by the destructor
};

/// Run `read` under a ReadCrashGuard for `file`: the read scope calc gives its scripts, whose
/// load decodes files in the script library (which must not install handlers itself).
void guardedRead(const std::filesystem::path& file, const std::function<void()>& read);

} // namespace strata::cli
