// Hand-made cases for the three criteria and the registry.
#include "algorithms/CriterionRegistry.h"
#include "algorithms/FrameLabelling.h"
#include "model/data/Error.h"

#include <gtest/gtest.h>
#include <random>

using namespace coalesce;
using namespace coalesce::algorithms;

namespace {

model::ParticleFrame frameOf(const std::vector<glm::dvec3>& positions, const model::Box& box,
                             std::vector<std::uint32_t> types = {}) {
    model::ParticleFrame frame;
    frame.box = box;
    frame.positions = positions;
    for (std::size_t i = 0; i < positions.size(); ++i)
        frame.ids.push_back(std::int64_t(i) + 1);
    frame.typeIndices = types.empty() ? std::vector<std::uint32_t>(positions.size(), 0) : types;
    frame.typeNames = {"1", "2"};
    return frame;
}

model::ParticleTypes twoTypes(double mass1 = 1.0, double mass2 = 1.0) {
    model::ParticleTypes types;
    types.ensure("1");
    types.ensure("2");
    auto a = types[0];
    a.mass = mass1;
    types.set(0, a);
    auto b = types[1];
    b.mass = mass2;
    types.set(1, b);
    return types;
}

model::ClusterLabels run(std::string_view kind, std::string_view parameters,
                         const model::ParticleFrame& frame,
                         const model::ParticleTypes& types = twoTypes()) {
    const ClusterCriterion& criterion = CriterionRegistry::instance().get(kind);
    model::ProgressToken progress;
    return criterion.label(frame, types, criterion.parse(parameters), progress, "test.dump");
}

const model::Box kBox = model::Box::orthogonal({0, 0, 0}, {10, 10, 10}, {true, true, true});

} // namespace

TEST(CriteriaTest, DistanceChainLinksAcrossThePeriodicBoundary) {
    // 9.5 -> 0.4 -> 1.3 along x: 0.9 apart through the boundary, plus a far monomer.
    const auto frame = frameOf({{9.5, 5, 5}, {0.4, 5, 5}, {1.3, 5, 5}, {5, 5, 5}}, kBox);
    const auto labels = run("distance", "cutoff=1.0", frame);
    EXPECT_EQ(labels.labels(), (std::vector<std::uint32_t>{1, 1, 1, 0}));
    EXPECT_EQ(labels.sizes(), std::vector<std::uint32_t>{3});
    // Without periodicity in x the chain breaks into a monomer and a pair.
    const auto open = frameOf(frame.positions,
                              model::Box::orthogonal({0, 0, 0}, {10, 10, 10}, {false, true, true}));
    EXPECT_EQ(run("distance", "cutoff=1.0", open).labels(),
              (std::vector<std::uint32_t>{0, 1, 1, 0}));
}

TEST(CriteriaTest, DistanceIsStrictAtTheCutOffAndMinSizeDropsSmallComponents) {
    const auto frame = frameOf({{1, 1, 1}, {2.5, 1, 1}, {5, 5, 5}, {5.5, 5, 5}, {6, 5, 5}}, kBox);
    EXPECT_EQ(run("distance", "cutoff=1.5", frame).labels(),
              (std::vector<std::uint32_t>{0, 0, 1, 1, 1}));
    EXPECT_EQ(run("distance", "cutoff=1.5,min_size=4", frame).clusterCount(), 0u);
    EXPECT_EQ(run("distance", "cutoff=1.5,min_size=1", frame).clusterCount(), 3u);
}

TEST(CriteriaTest, GeometricLiquidNeedsTheThresholdOfNeighbours) {
    // A centre with four neighbours is liquid; each neighbour has only the centre (vapour).
    // A second liquid centre with its own four shares a link only between liquid molecules.
    std::vector<glm::dvec3> p{{3, 3, 3}, {4, 3, 3}, {2, 3, 3}, {3, 4, 3}, {3, 2, 3}};
    auto labels = run("geometric", "cutoff=1.1,neighbours=4,min_size=1", frameOf(p, kBox));
    EXPECT_EQ(labels.labels(), (std::vector<std::uint32_t>{1, 0, 0, 0, 0}));
    labels = run("geometric", "cutoff=1.1,neighbours=1", frameOf(p, kBox));
    EXPECT_EQ(labels.labels(), (std::vector<std::uint32_t>{1, 1, 1, 1, 1}));
    // With neighbours=5 nobody is liquid.
    labels = run("geometric", "cutoff=1.1,neighbours=5,min_size=1", frameOf(p, kBox));
    EXPECT_EQ(labels.clusterCount(), 0u);
}

TEST(CriteriaTest, HillPairIsBoundOnlyWhenTheRelativeVelocityIsSmall) {
    // At r = 2^(1/6) U = -1; with mu = 1/2, KE = |dv|^2 / 4: bound below |dv| = 2.
    auto frame = frameOf({{3, 3, 3}, {3 + std::pow(2.0, 1.0 / 6.0), 3, 3}}, kBox);
    frame.velocities = {{0.99, 0, 0}, {-0.99, 0, 0}};
    EXPECT_EQ(run("hill", "", frame).clusterCount(), 1u);
    frame.velocities = {{1.01, 0, 0}, {-1.01, 0, 0}};
    EXPECT_EQ(run("hill", "", frame).clusterCount(), 0u);
    // Beyond rc = 2.5 sigma there is no attraction even at rest.
    auto far = frameOf({{3, 3, 3}, {5.6, 3, 3}}, kBox);
    far.velocities = {{0, 0, 0}, {0, 0, 0}};
    EXPECT_EQ(run("hill", "", far).clusterCount(), 0u);
    EXPECT_EQ(run("hill", "rc=3", far).clusterCount(), 1u);
    // At r = 2.45, U = -0.0185 and the shifted U - U(2.5) = -0.0022: a kinetic energy of
    // 0.01 (|dv| = 0.2) is bound by the plain potential only.
    far.positions[1].x = 3 + 2.45;
    far.velocities = {{0.1, 0, 0}, {-0.1, 0, 0}};
    EXPECT_EQ(run("hill", "", far).clusterCount(), 1u);
    EXPECT_EQ(run("hill", "shift=true", far).clusterCount(), 0u);
}

TEST(CriteriaTest, HillMixesTwoTypesByLorentzBerthelotAndUsesTheirMasses) {
    // sigma 1 and 2 -> sigma_12 = 1.5, minimum at 1.5 * 2^(1/6); eps 1 and 4 -> eps_12 = 2,
    // so U = -2 there. Masses 1 and 3 -> mu = 3/4: bound below |dv|^2 = 2 * 2 / (3/4) = 16/3.
    auto frame = frameOf({{3, 3, 3}, {3 + 1.5 * std::pow(2.0, 1.0 / 6.0), 3, 3}}, kBox, {0, 1});
    const auto types = twoTypes(1.0, 3.0);
    const double limit = std::sqrt(16.0 / 3.0);
    frame.velocities = {{0, 0, 0}, {0.99 * limit, 0, 0}};
    EXPECT_EQ(run("hill", "epsilon=1/4,sigma=1/2", frame, types).clusterCount(), 1u);
    frame.velocities = {{0, 0, 0}, {1.01 * limit, 0, 0}};
    EXPECT_EQ(run("hill", "epsilon=1/4,sigma=1/2", frame, types).clusterCount(), 0u);
    // The mass parameter overrides the type table: equal masses 1 give mu = 1/2.
    frame.velocities = {{0, 0, 0}, {std::sqrt(8.0) * 0.99, 0, 0}};
    EXPECT_EQ(run("hill", "epsilon=1/4,sigma=1/2,mass=1", frame, types).clusterCount(), 1u);
    EXPECT_EQ(run("hill", "epsilon=1/4,sigma=1/2", frame, types).clusterCount(), 0u);
}

TEST(CriteriaTest, HillWithoutVelocitiesOrWithTooFewTypeValuesNamesTheFile) {
    auto frame = frameOf({{3, 3, 3}, {4, 3, 3}}, kBox);
    try {
        run("hill", "", frame);
        FAIL() << "no error";
    } catch (const model::Error& e) {
        EXPECT_EQ(e.context().file, "test.dump");
        EXPECT_NE(e.message().find("velocities"), std::string::npos);
    }
    frame.velocities = {{0, 0, 0}, {0, 0, 0}};
    EXPECT_THROW(run("hill", "epsilon=1/2/3", frame), model::Error);
}

TEST(CriteriaTest, RegistryKnowsTheThreeCriteriaAndListsThemForAnUnknownKind) {
    EXPECT_EQ(CriterionRegistry::instance().all().size(), 3u);
    try {
        CriterionRegistry::instance().get("voronoi");
        FAIL() << "no error";
    } catch (const model::Error& e) {
        EXPECT_EQ(e.kind(), model::ErrorKind::UnknownKey);
        EXPECT_NE(e.message().find("distance, geometric, hill"), std::string::npos);
    }
}

// Labelling with several criteria at once shares searches: on a dense frame between close
// cut-offs (1.2 rides along 1.5, 0.7 searches on its own), on a sparse one every cut-off with
// the largest. Either way each criterion must give exactly what it gives alone.
TEST(CriteriaTest, LabellingTogetherGivesEachCriterionsOwnLabelsOnDenseAndSparseFrames) {
    const auto& registry = CriterionRegistry::instance();
    const std::vector<std::pair<std::string_view, std::string_view>> runs{
        {"distance", "cutoff=1.2,min_size=1"},
        {"geometric", "cutoff=1.5,neighbours=3"},
        {"distance", "cutoff=1.5"},
        {"geometric", "cutoff=1.2,neighbours=2"},
        {"distance", "cutoff=0.7"}};
    std::vector<model::ParameterValues> values;
    for (const auto& [kind, parameters] : runs)
        values.push_back(registry.get(kind).parse(parameters));
    std::vector<CriterionUse> uses;
    for (std::size_t r = 0; r < runs.size(); ++r)
        uses.push_back({&registry.get(runs[r].first), &values[r]});

    std::mt19937 rng(11);
    std::uniform_real_distribution<double> coordinate(0.0, 10.0);
    for (const std::size_t particles : {150u, 2500u}) { // 0.15 and 2.5 per unit volume
        std::vector<glm::dvec3> positions(particles);
        for (glm::dvec3& p : positions)
            p = {coordinate(rng), coordinate(rng), coordinate(rng)};
        const auto frame = frameOf(positions, kBox);
        model::ProgressToken progress;
        const std::vector<model::ClusterLabels> together =
            labelWithEach(frame, twoTypes(), uses, progress, "test.dump");
        ASSERT_EQ(together.size(), runs.size());
        for (std::size_t r = 0; r < runs.size(); ++r) {
            const model::ClusterLabels alone = run(runs[r].first, runs[r].second, frame);
            EXPECT_EQ(together[r].labels(), alone.labels()) << particles << " " << runs[r].second;
            EXPECT_GT(alone.clusterCount(), 0u) << particles << " " << runs[r].second;
        }
    }
}
