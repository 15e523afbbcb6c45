// The one "writing" progress counter of the NetCDF writers (stack and QuadStack files): 0
// first, the share of values written after each block, 1 last, each report once.

#include "io/netcdf/NcGroupWriter.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace strata::io {
namespace {

/// A progress callback that records every fraction (and checks the stage name).
ProgressFn recorder(std::vector<double>& seen) {
    return [&seen](std::string_view stage, double fraction) {
        EXPECT_EQ(stage, "writing");
        seen.push_back(fraction);
    };
}

TEST(WriteProgress, ReportsTheShareWrittenFromZeroToOne) {
    std::vector<double> seen;
    WriteProgress p(recorder(seen));
    p.start(8);
    p.advance(2);
    p.advance(4);
    p.finish(); // 6 of 8: the rest is reported as done
    EXPECT_EQ(seen, (std::vector<double>{0.0, 0.25, 0.75, 1.0}));
}

TEST(WriteProgress, FinishAddsNothingOnceTheTotalIsReached) {
    std::vector<double> seen;
    WriteProgress p(recorder(seen));
    p.start(4);
    p.advance(4);
    p.finish();
    EXPECT_EQ(seen, (std::vector<double>{0.0, 1.0}));
    seen.clear();
    p.start(0); // an empty model: nothing to count
    p.finish();
    EXPECT_EQ(seen, (std::vector<double>{0.0}));
}

TEST(WriteProgress, NoCallbackIsFine) {
    WriteProgress p{ProgressFn{}};
    p.start(3);
    p.advance(3);
    p.finish();
}

} // namespace
} // namespace strata::io
