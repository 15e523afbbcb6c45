// libFuzzer target of the BRO XML borehole reader: any bytes must give a borehole set or a
// strata::Error, never a crash, a hang, a leak or unbounded memory. Built with -DSTRATA_FUZZ=ON
// (clang); the bytes go through the same in-memory XmlSource as the SBRT-GML target.

#include "io/borehole/BoreholeReaders.hpp"
#include "strata/util/Error.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    try {
        (void)strata::io::detail::readBroXmlSource({"fuzz.xml", bytes, "BRO XML"}, {});
    } catch (const strata::Error&) {
        // Refusing bad input is the expected outcome.
    }
    return 0;
}
