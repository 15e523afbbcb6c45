#include "strata/util/AtomicFile.hpp"

#include "strata/util/Error.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <fcntl.h>
#include <system_error>
#include <unistd.h>

namespace strata {

namespace {
/// The prefix every temporary of `target` starts with: ".NAME.tmp", then "PID_N".
std::string tempPrefix(const std::filesystem::path& target) {
    return "." + target.filename().string() + ".tmp";
}

std::filesystem::path makeTempName(const std::filesystem::path& target) {
    static std::atomic<unsigned> counter{0};
    auto dir = target.parent_path();
    if (dir.empty()) dir = ".";
    // A hidden name beside the target keeps the rename on one file system (so it is atomic).
    for (int attempt = 0; attempt < 100; ++attempt) {
        auto name = tempPrefix(target) + std::to_string(::getpid()) + "_" +
                    std::to_string(counter++);
        auto candidate = dir / name;
        int fd = ::open(candidate.c_str(), O_CREAT | O_EXCL | O_WRONLY, 0644);
        if (fd >= 0) {
            ::close(fd);
            return candidate;
        }
        if (errno != EEXIST)
            throw IoError(target.string() + ": cannot create a temporary file in '" +
                          dir.string() + "': " + std::generic_category().message(errno));
    }
    throw IoError(target.string() + ": cannot find a free temporary file name");
}
} // namespace

std::optional<long> AtomicFile::temporaryOwner(const std::filesystem::path& target,
                                               const std::string& name) {
    auto prefix = tempPrefix(target);
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0)
        return std::nullopt;
    // The rest must be exactly PID "_" COUNTER, both decimal, so no other file ever matches.
    std::size_t i = prefix.size(), pidStart = i;
    long pid = 0;
    while (i < name.size() && name[i] >= '0' && name[i] <= '9' && i - pidStart < 10)
        pid = pid * 10 + (name[i++] - '0');
    if (i == pidStart || i >= name.size() || name[i] != '_') return std::nullopt;
    std::size_t counterStart = ++i;
    while (i < name.size() && name[i] >= '0' && name[i] <= '9') ++i;
    if (i == counterStart || i != name.size() || pid <= 0) return std::nullopt;
    return pid;
}

std::size_t AtomicFile::removeStaleTemporaries(const std::filesystem::path& target) {
    auto dir = target.parent_path();
    if (dir.empty()) dir = ".";
    std::size_t removed = 0;
    std::error_code ec;
    std::filesystem::directory_iterator it(dir, ec), end;
    // Cleaning up is a courtesy: an unreadable folder or a file that vanished is no error.
    for (; !ec && it != end; it.increment(ec)) {
        auto pid = temporaryOwner(target, it->path().filename().string());
        if (!pid || *pid == static_cast<long>(::getpid())) continue;
        // ESRCH only: EPERM means the process exists under another user and may still write.
        if (::kill(static_cast<pid_t>(*pid), 0) == 0 || errno != ESRCH) continue;
        std::error_code rmEc;
        if (std::filesystem::remove(it->path(), rmEc)) ++removed;
    }
    return removed;
}

AtomicFile::AtomicFile(std::filesystem::path target) : m_target(std::move(target)) {
    removeStaleTemporaries(m_target);
    m_temp = makeTempName(m_target);
}

AtomicFile::~AtomicFile() {
    if (!m_committed) {
        std::error_code ec;
        std::filesystem::remove(m_temp, ec);
    }
}

void AtomicFile::commit() {
    std::error_code ec;
    std::filesystem::rename(m_temp, m_target, ec);
    if (ec)
        throw IoError(m_target.string() + ": cannot rename the temporary file onto it: " +
                      ec.message());
    m_committed = true;
}

} // namespace strata
