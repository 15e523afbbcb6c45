// libFuzzer target of the QuadStack NetCDF reader: any bytes must give a QuadStack or a
// strata::Error, never a crash in Strata's code, a leak or unbounded memory; what is read
// is sampled and expanded to stacks, so a file that passes the reader's checks cannot make
// those read out of bounds either. Crashes and hangs inside libhdf5 / libnetcdf are listed
// in KNOWN.md. Built with -DSTRATA_FUZZ=ON (clang).

#include "MemoryFile.hpp"
#include "strata/io/netcdf/QuadStackNetcdf.hpp"
#include "strata/util/Error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    strata::fuzz::MemoryFile file(data, size, ".qs.nc");
    if (!file.ok()) return 0;
    try {
        const auto qs = strata::io::readQuadStackNetcdf(file.path());
        const auto& g = qs.grid();
        (void)qs.sample({g.x0 + 0.5 * g.dx, g.y0 + 0.5 * g.dy, qs.zBase() + 1.0});
        if (qs.cellCount() <= 4096) (void)qs.toStackGrid();
    } catch (const strata::Error&) {
        // Refusing bad input is the expected outcome.
    }
    return 0;
}
