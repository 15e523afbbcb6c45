// libFuzzer target of the raw-voxel JSON sidecar parser: any bytes must give a sidecar or a
// strata::Error (never a crash, a leak, or an exception of nlohmann::json escaping).

#include "MemoryFile.hpp"
#include "io/voxel/RawSidecar.hpp"
#include "strata/util/Error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    strata::fuzz::MemoryFile file(data, size, ".json");
    if (!file.ok()) return 0;
    try {
        (void)strata::io::detail::readRawSidecar(file.path());
    } catch (const strata::Error&) {
        // Refusing bad input is the expected outcome.
    }
    return 0;
}
