// Where one run's tracks belong in another run's diagram: the exact molecule-weighted mean of
// the reference centres of the tracks sharing their molecules, frames joined by timestep, the
// reference's hidden tracks ignored, inconsistent inputs refused, cancellation honoured.
#include "algorithms/TrackAnchors.h"

#include "model/data/Error.h"
#include "tests/support/HandLabelledRun.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace coalesce;
using algorithms::trackAnchors;

namespace {

model::DiagramLayout layoutOf(std::vector<double> centres) {
    model::DiagramLayout layout;
    layout.centre = std::move(centres);
    layout.height = 100.0;
    return layout;
}

} // namespace

TEST(TrackAnchorsTest, AnchorIsTheSharedMoleculeWeightedMeanOfTheReferenceCentres) {
    // Reference: two clusters of four over two frames (tracks 0 and 1). The other run sees
    // particles 1-6 as one cluster (1-4 of track 0, 5-6 of track 1) and 7-8 as another.
    const tests::HandLabelledRun reference =
        tests::handLabelledRun({{1, 1, 1, 1, 2, 2, 2, 2}, {1, 1, 1, 1, 2, 2, 2, 2}}, {0, 10});
    const tests::HandLabelledRun other =
        tests::handLabelledRun({{1, 1, 1, 1, 1, 1, 2, 2}, {1, 1, 1, 1, 1, 1, 2, 2}}, {0, 10});
    model::ProgressToken progress;
    const auto anchors =
        trackAnchors(reference.parts(), layoutOf({10.0, 40.0}), other.parts(), progress);
    ASSERT_EQ(anchors.size(), 2u);
    EXPECT_DOUBLE_EQ(anchors[0].centre, (4 * 10.0 + 2 * 40.0) / 6.0);
    EXPECT_DOUBLE_EQ(anchors[0].molecules, 12.0); // six shared molecules in each of two frames
    EXPECT_DOUBLE_EQ(anchors[1].centre, 40.0);
    EXPECT_DOUBLE_EQ(anchors[1].molecules, 4.0);
}

TEST(TrackAnchorsTest, FramesAreJoinedByTimestepAndHiddenReferenceTracksAnchorNothing) {
    // The other run starts one frame later; at its last frame, whose timestep the reference
    // lacks, its cluster would join track 1.
    const tests::HandLabelledRun reference =
        tests::handLabelledRun({{1, 1, 2, 2}, {1, 1, 2, 2}}, {0, 10});
    const tests::HandLabelledRun other =
        tests::handLabelledRun({{1, 1, 0, 0}, {0, 0, 1, 1}}, {10, 20});
    model::ProgressToken progress;
    const auto anchors =
        trackAnchors(reference.parts(), layoutOf({3.0, 7.0}), other.parts(), progress);
    ASSERT_EQ(anchors.size(), 2u);
    EXPECT_DOUBLE_EQ(anchors[0].centre, 3.0);
    EXPECT_FALSE(anchors[1].exists());
    EXPECT_TRUE(std::isnan(anchors[1].centre));
    // Track 0 of the reference hidden: nothing anchors the other run's first track.
    const auto hidden =
        trackAnchors(reference.parts(), layoutOf({model::DiagramLayout::kNotShown, 7.0}),
                     other.parts(), progress);
    EXPECT_FALSE(hidden[0].exists());
}

TEST(TrackAnchorsTest, RefusesRunsWhoseLabelsAndTracksDifferAndHonoursCancellation) {
    const tests::HandLabelledRun reference =
        tests::handLabelledRun({{1, 1, 2, 2}, {1, 1, 2, 2}}, {0, 10});
    tests::HandLabelledRun broken = tests::handLabelledRun({{1, 1, 0, 0}, {1, 1, 0, 0}}, {0, 10});
    broken.timesteps.pop_back();
    model::ProgressToken progress;
    EXPECT_THROW(trackAnchors(reference.parts(), layoutOf({1.0, 2.0}), broken.parts(), progress),
                 model::Error);
    progress.cancel();
    EXPECT_THROW(trackAnchors(reference.parts(), layoutOf({1.0, 2.0}), reference.parts(), progress),
                 model::Cancelled);
}
