// libFuzzer target of the AGS 4 / AGS 3 borehole reader: any bytes must give a borehole set
// or a strata::Error, never a crash, a hang, a leak or another exception. The reader takes a
// path, so each input is written to one temporary file of this process.

#include "strata/io/borehole/BoreholeRead.hpp"
#include "strata/util/Error.hpp"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::filesystem::path path =
        std::filesystem::temp_directory_path() /
        ("strata_ags_fuzz_" + std::to_string(getpid()) + ".ags");
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    }
    // Both dialects on every input: the detection would send most mutations to one.
    for (auto format : {strata::io::BoreholeFormat::Ags4, strata::io::BoreholeFormat::Ags3}) {
        strata::io::BoreholeReadOptions options;
        options.format = format;
        try {
            (void)strata::io::readBoreholes(path, options);
        } catch (const strata::Error&) {
            // Refusing bad input is the expected outcome.
        }
    }
    return 0;
}
