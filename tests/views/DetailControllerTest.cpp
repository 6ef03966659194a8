// The level-of-detail controller: loads map to a pixel scale and a sphere fraction whose
// cost ratio is the load, and frame times pull the load towards the budget.
#include "views/render/DetailController.h"

#include <cmath>
#include <gtest/gtest.h>

using coalesce::views::render::DetailController;

TEST(DetailControllerTest, LoadsMapToResolutionFirstThenFewerSpheres) {
    EXPECT_EQ(DetailController::forLoad(1.0), (DetailController::Detail{1.0, 1.0}));
    for (double load = 1.0; load >= DetailController::kMinLoad; load /= 1.7) {
        const DetailController::Detail d = DetailController::forLoad(load);
        EXPECT_GE(d.pixelScale, 1.0);
        EXPECT_LE(d.pixelScale, DetailController::kMaxPixelScale);
        EXPECT_GT(d.sphereFraction, 0.0);
        EXPECT_LE(d.sphereFraction, 1.0);
        EXPECT_NEAR(d.sphereFraction / (d.pixelScale * d.pixelScale), load, 1e-12 + 1e-9 * load);
    }
    // Out of range or nonsense: clamped, never beyond the limits.
    EXPECT_EQ(DetailController::forLoad(5.0), DetailController::forLoad(1.0));
    EXPECT_EQ(DetailController::forLoad(std::nan("")), DetailController::forLoad(1.0));
    EXPECT_EQ(DetailController::forLoad(0.0).sphereFraction,
              DetailController::forLoad(DetailController::kMinLoad).sphereFraction);
}

TEST(DetailControllerTest, FrameTimesPullTheLoadTowardsTheBudget) {
    // A software renderer's frame: a fixed part plus a part that scales with the load.
    const auto frameMilliseconds = [](double load) { return 8.0 + 900.0 * load; };
    DetailController controller(50.0);
    for (int frame = 0; frame < 30; ++frame)
        controller.frameTook(frameMilliseconds(controller.load()));
    // Aimed below the budget, so that frames scattered about the aim keep it.
    EXPECT_NEAR(frameMilliseconds(controller.load()), DetailController::kAimedShareOfBudget * 50.0,
                2.0)
        << controller.load();
    // Faster frames let the load rise back, to full quality at most.
    for (int frame = 0; frame < 60; ++frame)
        controller.frameTook(10.0);
    EXPECT_EQ(controller.load(), 1.0);
}

TEST(DetailControllerTest, ADisabledBudgetOrABadTimeChangesNothing) {
    DetailController off(0.0);
    EXPECT_FALSE(off.enabled());
    off.frameTook(1000.0);
    EXPECT_EQ(off.load(), 1.0);
    DetailController on;
    EXPECT_EQ(on.budget(), DetailController::kDefaultBudgetMilliseconds);
    on.frameTook(std::nan(""));
    on.frameTook(-3.0);
    EXPECT_EQ(on.load(), 1.0);
    on.setBudget(std::nan(""));
    EXPECT_FALSE(on.enabled());
    // One very slow frame drops the load by a bounded step, not to the floor.
    DetailController slow(50.0);
    slow.frameTook(1e9);
    EXPECT_DOUBLE_EQ(slow.load(), 0.25);
}
