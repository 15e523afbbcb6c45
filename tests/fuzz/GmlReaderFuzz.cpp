// libFuzzer target of the SBRT-GML reader: any bytes must give a grid or a strata::Error,
// never a crash, a hang, a leak or unbounded memory. Built with -DSTRATA_FUZZ=ON (clang).

#include "io/gml/GmlRead.hpp"
#include "strata/util/Error.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    try {
        (void)strata::io::gml::readGmlSource({"fuzz.gml", bytes, "SBRT-GML"}, {});
    } catch (const strata::Error&) {
        // Refusing bad input is the expected outcome.
    }
    return 0;
}
