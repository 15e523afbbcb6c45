#pragma once
// Private to io: how much memory an input file can justify, so a forged header cannot make a
// reader allocate without bound.

#include <cstdint>
#include <filesystem>

namespace strata::io {

/// Largest deflate expansion ratio (zlib's theoretical maximum is about 1032:1).
inline constexpr std::uint64_t kMaxDeflateRatio = 1032;

/// Throw ValueError naming the file and the sizes unless `bytesNeeded` bytes of decoded data
/// can come from this file: compressed formats are allowed kMaxDeflateRatio times the file
/// size, uncompressed ones the file size itself (else the file is truncated). `what` names
/// the array in the message.
void checkDecodedSize(const std::filesystem::path& file, std::uint64_t bytesNeeded,
                      bool compressed, const char* what);

/// Multiply sizes, throwing ValueError naming `what` on 64-bit overflow.
std::uint64_t checkedProduct(std::initializer_list<std::uint64_t> factors, const char* what);

} // namespace strata::io
