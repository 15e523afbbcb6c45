#include "io/common/InputLimits.hpp"

#include "strata/util/Error.hpp"

#include <string>
#include <system_error>

namespace strata::io {

void checkDecodedSize(const std::filesystem::path& file, std::uint64_t bytesNeeded,
                      bool compressed, const char* what) {
    std::error_code ec;
    auto size = std::filesystem::file_size(file, ec);
    if (ec) throw IoError(file.string() + ": cannot read the file size: " + ec.message());
    if (!compressed) {
        if (bytesNeeded > size)
            throw ValueError(file.string() + ": " + what + " needs " + std::to_string(bytesNeeded) +
                             " bytes but the file has only " + std::to_string(size) +
                             "; the file is truncated or its header is wrong");
        return;
    }
    if (bytesNeeded / kMaxDeflateRatio > size)
        throw ValueError(file.string() + ": " + what + " declares " + std::to_string(bytesNeeded) +
                         " bytes of data, more than a " + std::to_string(size) +
                         "-byte compressed file can hold (at most " +
                         std::to_string(kMaxDeflateRatio) + "x); refusing to allocate it");
}

std::uint64_t checkedProduct(std::initializer_list<std::uint64_t> factors, const char* what) {
    std::uint64_t p = 1;
    for (auto f : factors) {
        if (f != 0 && p > UINT64_MAX / f)
            throw ValueError(std::string(what) + ": size overflows 64 bits");
        p *= f;
    }
    return p;
}

} // namespace strata::io
