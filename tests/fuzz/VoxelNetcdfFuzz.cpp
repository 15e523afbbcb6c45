// libFuzzer target of the voxel NetCDF reader (CF / GeoTOP layouts, classic and NetCDF-4):
// any bytes must give a volume or a strata::Error, never a crash in Strata's code, a leak or
// unbounded memory. Crashes and hangs inside libhdf5 / libnetcdf are listed in KNOWN.md.

#include "MemoryFile.hpp"
#include "strata/io/voxel/VoxelNetcdf.hpp"
#include "strata/util/Error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
#ifdef STRATA_FUZZ_CLASSIC_ONLY
    // The classic-format variant: libhdf5 1.10 dies on damaged NetCDF-4 metadata about once
    // in 20 inputs (KNOWN.md), which keeps the full target at ~100 runs/s in fork mode; the
    // classic path reaches the same checks of Strata's reader in process, so it is fuzzed
    // to millions of runs on its own.
    if (!strata::fuzz::isClassicNetcdf(data, size)) return 0;
#endif
    strata::fuzz::MemoryFile file(data, size, ".nc");
    if (!file.ok()) return 0;
    try {
        (void)strata::io::readVoxelNetcdf(file.path());
    } catch (const strata::Error&) {
        // Refusing bad input is the expected outcome.
    }
    return 0;
}
