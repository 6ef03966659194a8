// The artefact indicators of a whole run (the dev trajectory, distance criterion): exactly what
// the flicker and recondensation detectors find with the declared parameters plus one
// box-spanning artefact per cluster record that spans the box, and the cluster-frames the rate
// is per; parameters parsed against their one declaration.
#include "algorithms/ArtefactDetector.h"

#include "algorithms/FlickerDetector.h"
#include "algorithms/RecondensationDetector.h"
#include "model/data/Error.h"
#include "tests/support/ComputedClusterRun.h"
#include "tests/support/DevTrajectory.h"

#include <gtest/gtest.h>

using namespace coalesce;
using algorithms::ArtefactDetector;

namespace {

std::vector<model::Artefact> ofKind(const model::Artefacts& artefacts, model::ArtefactKind kind) {
    std::vector<model::Artefact> found;
    for (const model::Artefact& a : artefacts.ranked())
        if (a.kind == kind)
            found.push_back(a);
    return found;
}

// `found` ranked as model::Artefacts ranks one kind.
std::vector<model::Artefact> ranked(std::vector<model::Artefact> found) {
    return model::Artefacts(std::move(found), 1).ranked();
}

} // namespace

TEST(ArtefactDetectorTest, ARunsArtefactsAreWhatEachDetectorFindsWithTheDeclaredParameters) {
    const auto dev = tests::openDevTrajectory();
    const auto run =
        tests::computeRun(dev->trajectory, dev->trajectory.types, "distance:cutoff=1.5");
    const ArtefactDetector detector(model::parseParameters(
        ArtefactDetector::parameters(),
        "flicker_frames=2,recondensation_fraction=0.8,recondensation_window=4", "test"));
    model::ProgressToken progress;

    const model::Artefacts artefacts = detector.detect(*run, progress);

    EXPECT_EQ(ofKind(artefacts, model::ArtefactKind::Flicker),
              ranked(algorithms::detectFlickers(run->tracks(), run->flowGroups(), 2)));
    EXPECT_EQ(ofKind(artefacts, model::ArtefactKind::Recondensation),
              ranked(algorithms::detectRecondensations(run->tracks(), run->flowGroups(), 4, 0.8)));
    std::size_t spanning = 0, clusterFrames = 0;
    for (std::size_t f = 0; f < run->frameCount(); ++f) {
        clusterFrames += run->properties(f).clusterCount();
        for (const model::ClusterRecord& r : run->properties(f).clusters())
            spanning += r.spansBox();
    }
    EXPECT_EQ(artefacts.count(model::ArtefactKind::BoxSpanning), spanning);
    EXPECT_EQ(artefacts.clusterFrames(), clusterFrames);
    EXPECT_GT(artefacts.count(model::ArtefactKind::Flicker), 0u);
}

TEST(ArtefactDetectorTest, DefaultsAreThreeFramesNineTenthsAndAThreeFrameWindow) {
    const model::ParameterValues defaults =
        model::parseParameters(ArtefactDetector::parameters(), "", "test");
    EXPECT_EQ(defaults.integer("flicker_frames"), 3);
    EXPECT_DOUBLE_EQ(defaults.real("recondensation_fraction"), 0.9);
    EXPECT_EQ(defaults.integer("recondensation_window"), 3);
}

TEST(ArtefactDetectorTest, AWindowShorterThanAnExcursionIsRefused) {
    EXPECT_THROW(
        model::parseParameters(ArtefactDetector::parameters(), "recondensation_window=1", "test"),
        model::Error);
}
