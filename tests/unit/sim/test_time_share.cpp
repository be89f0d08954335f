// The sampled share of the plate's time: the clock's own cost comes off both the part and the
// window, and a descheduled window does not move it.
#include <gtest/gtest.h>

#include "pdamp/sim/time_share.hpp"

namespace pdamp {
namespace {

TEST(SampledTimeShare, SubtractsTheClockReadsFromPartAndWindow) {
    // 64 steps of 1 us, 60 ns of them in the plate, each timed with reads of 20 ns: the part
    // measures 64 (60 + 20) ns, the window 64 (1000 + 40) ns.
    SampledTimeShare share(20e-9);
    share.add_window(64 * 80e-9, 64 * 1040e-9, 64);
    EXPECT_NEAR(share.share(), 0.06, 1e-12);
}

TEST(SampledTimeShare, IgnoresADescheduledWindow) {
    // Five windows at 5 %, one where a 4 ms time slice fell inside a timed plate step: a sum of
    // the intervals would read 5.9 % over the six windows, the median reads 5 %.
    SampledTimeShare share(0.0);
    for (int w = 0; w < 5; ++w) {
        share.add_window(3.2e-6, 64e-6, 64);
    }
    share.add_window(3.2e-6 + 4e-3, 64e-6 + 4e-3, 64);
    EXPECT_EQ(share.windows(), 6);
    EXPECT_NEAR(share.share(), 0.05, 1e-12);
}

TEST(SampledTimeShare, MedianOfAnEvenCountAndNoWindows) {
    SampledTimeShare share(0.0);
    EXPECT_EQ(share.share(), 0.0);
    share.add_window(1.0, 10.0, 1);
    share.add_window(3.0, 10.0, 1);
    EXPECT_NEAR(share.share(), 0.2, 1e-15);
}

}  // namespace
}  // namespace pdamp
