#pragma once
// Fuzz input as a file the readers open by path: the bytes written to /dev/shm (memory, no
// disk), one file per process. The readers are fuzzed through the path API users reach,
// which bounds allocations by the file size (nc_open_mem would bypass that check and the
// format detection). Not a memfd: libnetcdf resolves /proc/self/fd/N to the memfd's
// "/memfd:... (deleted)" name and fails to open it.

#include <fcntl.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace strata::fuzz {

/// True if the bytes start as a classic NetCDF file does ("CDF" and a version byte 1, 2 or
/// 5), which libnetcdf reads with its own code, never libhdf5's.
inline bool isClassicNetcdf(const std::uint8_t* data, std::size_t size) {
    return size >= 4 && std::memcmp(data, "CDF", 3) == 0 &&
           (data[3] == 1 || data[3] == 2 || data[3] == 5);
}

/// One input as a readable path; the file is removed by the destructor.
class MemoryFile {
  public:
    /// Write `size` bytes to a per-process file whose name ends in `suffix` (".nc", ".json").
    MemoryFile(const std::uint8_t* data, std::size_t size, const char* suffix)
        : m_path(std::string(::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp") +
                 "/strata-fuzz-" + std::to_string(::getpid()) + suffix) {
        const int fd = ::open(m_path.c_str(), O_CREAT | O_TRUNC | O_WRONLY, 0600);
        if (fd < 0) return;
        std::size_t done = 0;
        while (done < size) {
            const ssize_t n = ::write(fd, data + done, size - done);
            if (n <= 0) break;
            done += std::size_t(n);
        }
        m_ok = ::close(fd) == 0 && done == size;
    }
    ~MemoryFile() { ::unlink(m_path.c_str()); }
    MemoryFile(const MemoryFile&) = delete;
    MemoryFile& operator=(const MemoryFile&) = delete;
    /// False if the file could not be written (the input is skipped).
    bool ok() const { return m_ok; }
    /// The path the readers open.
    const std::string& path() const { return m_path; }

  private:
    std::string m_path;
    bool m_ok = false;
};

} // namespace strata::fuzz
