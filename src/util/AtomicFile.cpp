#include "strata/util/AtomicFile.hpp"

#include "strata/util/Error.hpp"

#include <atomic>
#include <fcntl.h>
#include <system_error>
#include <unistd.h>

namespace strata {

namespace {
std::filesystem::path makeTempName(const std::filesystem::path& target) {
    static std::atomic<unsigned> counter{0};
    auto dir = target.parent_path();
    if (dir.empty()) dir = ".";
    // A hidden name beside the target keeps the rename on one file system (so it is atomic).
    for (int attempt = 0; attempt < 100; ++attempt) {
        auto name = "." + target.filename().string() + ".tmp" + std::to_string(::getpid()) + "_" +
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

AtomicFile::AtomicFile(std::filesystem::path target)
    : m_target(std::move(target)), m_temp(makeTempName(m_target)) {}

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
