// Molecules from mol IDs: centres unwrapped across periodic faces, mass weighting, centre-of-mass
// velocity, composite types, interleaved atoms, bad input, and labels mapped back to atoms.
#include "algorithms/MoleculeGrouping.h"

#include "algorithms/CriterionRegistry.h"
#include "model/data/Error.h"
#include "tests/support/FrameBuilder.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <map>

using namespace coalesce;
using namespace coalesce::algorithms;

namespace {

constexpr auto kIneligible = model::ClusterLabels::kIneligible;
const std::string kSource = "molecules.dump";

// Atoms with IDs 101, 102, ... so that they cannot be mistaken for mol IDs; all of type "A"
// unless `typeIndices` says otherwise.
model::ParticleFrame atomsOf(const model::Box& box, std::vector<glm::dvec3> positions,
                             std::vector<std::int64_t> moleculeIds,
                             std::vector<std::uint32_t> typeIndices = {},
                             std::vector<std::string> typeNames = {"A"}) {
    model::ParticleFrame frame = tests::frameOfParticles(
        box, std::move(positions), 101, std::move(typeIndices), std::move(typeNames));
    frame.timestep = 4200;
    frame.moleculeIds = std::move(moleculeIds);
    return frame;
}

const model::ParticleTypes kUnitMass = tests::typesWithMasses({{"A", 1.0}});
const model::Box kPeriodicBox = model::Box::orthogonal({0, 0, 0}, {10, 10, 10}, {true, true, true});
const model::Box kOpenBox = model::Box::orthogonal({0, 0, 0}, {10, 10, 10}, {false, false, false});

// Distance between two points through the periodic boundaries.
double periodicDistance(const model::Box& box, const glm::dvec3& a, const glm::dvec3& b) {
    return glm::length(box.minimumImage(a - b));
}

bool insideBox(const model::Box& box, const glm::dvec3& p) {
    const glm::dvec3 f = box.toFractional(p);
    return f.x >= 0.0 && f.x < 1.0 && f.y >= 0.0 && f.y < 1.0 && f.z >= 0.0 && f.z < 1.0;
}

std::string errorOf(const model::ParticleFrame& atoms, const model::ParticleTypes& types) {
    try {
        groupIntoMolecules(atoms, types, kSource);
    } catch (const model::Error& e) {
        return e.what();
    }
    return "no error";
}

} // namespace

TEST(MoleculeGroupingTest, DiatomicStraddlingAPeriodicFaceHasItsCentreOnTheFace) {
    // Molecule 1 sits 0.4 either side of the x = 0 / x = 10 face; molecule 2 is centred 0.1
    // beyond it. Averaging the wrapped positions would put both near x = 5.
    const auto atoms =
        atomsOf(kPeriodicBox, {{9.6, 5, 5}, {0.4, 5, 5}, {9.9, 2, 3}, {0.3, 2, 3}}, {1, 1, 2, 2});
    const MoleculeFrame grouping = groupIntoMolecules(atoms, kUnitMass, kSource);
    ASSERT_EQ(grouping.molecules.size(), 2u);
    EXPECT_LT(periodicDistance(kPeriodicBox, grouping.molecules.positions[0], {0, 5, 5}), 1e-12);
    EXPECT_LT(periodicDistance(kPeriodicBox, grouping.molecules.positions[1], {0.1, 2, 3}), 1e-12);
    for (const glm::dvec3& centre : grouping.molecules.positions)
        EXPECT_TRUE(insideBox(kPeriodicBox, centre));
    EXPECT_NEAR(grouping.molecules.positions[1].x, 0.1, 1e-12);
}

TEST(MoleculeGroupingTest, MoleculeStraddlingATiltedFaceIsUnwrappedAlongTheTiltedCellVector) {
    // Triclinic cell, b tilted by 3 along x: the atoms are 0.04 b apart through the b face.
    const model::Box box({0, 0, 0}, glm::dmat3({10, 0, 0}, {3, 10, 0}, {0, 0, 10}),
                         {true, true, true});
    const auto atoms = atomsOf(
        box, {box.toCartesian({0.5, 0.98, 0.5}), box.toCartesian({0.5, 0.02, 0.5})}, {9, 9});
    const MoleculeFrame grouping = groupIntoMolecules(atoms, kUnitMass, kSource);
    ASSERT_EQ(grouping.molecules.size(), 1u);
    EXPECT_LT(
        periodicDistance(box, grouping.molecules.positions[0], box.toCartesian({0.5, 0, 0.5})),
        1e-12);
    EXPECT_TRUE(insideBox(box, grouping.molecules.positions[0]));
}

TEST(MoleculeGroupingTest, CentreIsMassWeightedAndMassIsTheSumOfTheAtoms) {
    // Masses 1 and 3 at x = 2 and x = 6: the centre is three quarters of the way, at x = 5.
    const auto types = tests::typesWithMasses({{"H", 1.0}, {"X", 3.0}});
    const auto atoms = atomsOf(kOpenBox, {{2, 5, 5}, {6, 5, 5}}, {1, 1}, {0, 1}, {"H", "X"});
    const MoleculeFrame grouping = groupIntoMolecules(atoms, types, kSource);
    ASSERT_EQ(grouping.molecules.size(), 1u);
    EXPECT_NEAR(glm::length(grouping.molecules.positions[0] - glm::dvec3(5, 5, 5)), 0.0, 1e-12);
    EXPECT_EQ(grouping.masses, std::vector<double>{4.0});
}

TEST(MoleculeGroupingTest, VelocityIsTheCentreOfMassVelocityAndAbsentWithoutAtomVelocities) {
    const auto types = tests::typesWithMasses({{"H", 1.0}, {"X", 3.0}});
    auto atoms = atomsOf(kPeriodicBox, {{2, 5, 5}, {3, 5, 5}}, {1, 1}, {0, 1}, {"H", "X"});
    EXPECT_TRUE(groupIntoMolecules(atoms, types, kSource).molecules.velocities.empty());
    // (1·(1, 0, 0) + 3·(-1, 2, 0)) / 4
    atoms.velocities = {{1, 0, 0}, {-1, 2, 0}};
    const MoleculeFrame grouping = groupIntoMolecules(atoms, types, kSource);
    ASSERT_EQ(grouping.molecules.velocities.size(), 1u);
    EXPECT_NEAR(glm::length(grouping.molecules.velocities[0] - glm::dvec3(-0.5, 1.5, 0)), 0.0,
                1e-15);
}

TEST(MoleculeGroupingTest, MixedMoleculeGetsItsSortedDistinctTypeNamesJoinedWithPlus) {
    // CO2 (atoms O, C, O) and CO share the composite type "C+O"; an argon dimer stays "Ar".
    model::ParticleTypes types; // element masses: C 12.011, O 15.999, Ar 39.948
    for (const char* name : {"O", "C", "Ar"})
        types.ensure(name);
    const std::vector<glm::dvec3> positions{{1, 1, 1}, {2, 1, 1}, {3, 1, 1}, {5, 5, 5},
                                            {6, 5, 5}, {1, 8, 8}, {2, 8, 8}};
    const auto atoms = atomsOf(kPeriodicBox, positions, {1, 1, 1, 3, 3, 2, 2},
                               {0, 1, 0, 2, 2, 1, 0}, {"O", "C", "Ar"});
    const MoleculeFrame grouping = groupIntoMolecules(atoms, types, kSource);
    EXPECT_EQ(grouping.molecules.ids, (std::vector<std::int64_t>{1, 3, 2}));
    EXPECT_EQ(grouping.molecules.typeNames, (std::vector<std::string>{"C+O", "Ar"}));
    EXPECT_EQ(grouping.molecules.typeIndices, (std::vector<std::uint32_t>{0, 1, 0}));
    ASSERT_EQ(grouping.masses.size(), 3u);
    EXPECT_NEAR(grouping.masses[0], 12.011 + 2 * 15.999, 1e-12);
    EXPECT_NEAR(grouping.masses[1], 2 * 39.948, 1e-12);
    EXPECT_NEAR(grouping.masses[2], 12.011 + 15.999, 1e-12);
}

TEST(MoleculeGroupingTest, InterleavedAtomsAreGroupedByMolIdInOrderOfFirstAppearance) {
    const auto atoms =
        atomsOf(kPeriodicBox, {{1, 1, 1}, {5, 5, 5}, {2, 1, 1}, {8, 2, 2}, {6, 5, 5}, {8, 4, 2}},
                {7, 3, 7, 5, 3, 5});
    const MoleculeFrame grouping = groupIntoMolecules(atoms, kUnitMass, kSource);
    EXPECT_EQ(grouping.molecules.ids, (std::vector<std::int64_t>{7, 3, 5}));
    EXPECT_EQ(grouping.moleculeOfAtom, (std::vector<std::uint32_t>{0, 1, 0, 2, 1, 2}));
    EXPECT_EQ(grouping.masses, (std::vector<double>{2.0, 2.0, 2.0}));
    const std::vector<glm::dvec3> centres{{1.5, 1, 1}, {5.5, 5, 5}, {8, 3, 2}};
    for (std::size_t m = 0; m < centres.size(); ++m)
        EXPECT_NEAR(glm::length(grouping.molecules.positions[m] - centres[m]), 0.0, 1e-12) << m;
    EXPECT_EQ(grouping.molecules.timestep, 4200);
    EXPECT_EQ(grouping.molecules.box, kPeriodicBox);
    EXPECT_NO_THROW(grouping.molecules.validate(kSource));
}

TEST(MoleculeGroupingTest, FrameWithoutMolColumnIsRefusedNamingTheSource) {
    auto atoms = atomsOf(kPeriodicBox, {{1, 1, 1}, {2, 1, 1}}, {});
    const std::string message = errorOf(atoms, kUnitMass);
    EXPECT_NE(message.find("molecule grouping needs a mol column"), std::string::npos) << message;
    EXPECT_NE(message.find(kSource), std::string::npos) << message;
    EXPECT_NE(message.find("4200"), std::string::npos) << message;
}

TEST(MoleculeGroupingTest, TypeMissingFromTheTableOrWithoutPositiveMassIsRefused) {
    const auto atoms = atomsOf(kPeriodicBox, {{1, 1, 1}, {2, 1, 1}}, {1, 1}, {0, 1}, {"A", "B"});
    std::string message = errorOf(atoms, kUnitMass);
    EXPECT_NE(message.find("missing from the type table"), std::string::npos) << message;
    EXPECT_NE(message.find("'B'"), std::string::npos) << message;
    message = errorOf(atoms, tests::typesWithMasses({{"A", 1.0}, {"B", 0.0}}));
    EXPECT_NE(message.find("no positive mass"), std::string::npos) << message;
    EXPECT_NE(message.find("mass of type B"), std::string::npos) << message;
    EXPECT_NE(message.find(kSource), std::string::npos) << message;
}

TEST(MoleculeGroupingTest, NonFinitePositionIsRefusedNamingTheAtom) {
    const auto atoms = atomsOf(
        kPeriodicBox, {{1, 1, 1}, {2, std::numeric_limits<double>::quiet_NaN(), 1}}, {1, 1});
    const std::string message = errorOf(atoms, kUnitMass);
    EXPECT_NE(message.find("atom 102 has a non-finite position"), std::string::npos) << message;
    EXPECT_NE(message.find("nan"), std::string::npos) << message;
    EXPECT_NE(message.find(kSource), std::string::npos) << message;
}

TEST(MoleculeGroupingTest, AtomInNoMoleculeIsRefused) {
    const auto atoms = atomsOf(kPeriodicBox, {{1, 1, 1}, {2, 1, 1}}, {1, 0});
    const std::string message = errorOf(atoms, kUnitMass);
    EXPECT_NE(message.find("atom 102 belongs to no molecule"), std::string::npos) << message;
    EXPECT_NE(message.find("field 'mol'"), std::string::npos) << message;
}

TEST(MoleculeGroupingTest, ExpandToAtomsGivesEachAtomItsMoleculesClusterAndKeepsVapourAtZero) {
    // Five molecules, atoms interleaved. Molecules 0 and 2 form a cluster, 3 and 4 another;
    // molecule 1 is a monomer of three atoms: vapour, although three atoms exceed min_size.
    const auto atoms = atomsOf(kPeriodicBox,
                               {{1, 1, 1},
                                {3, 3, 3},
                                {1, 2, 1},
                                {3, 4, 3},
                                {5, 5, 5},
                                {3, 3, 4},
                                {7, 7, 7},
                                {5, 6, 5},
                                {7, 8, 7}},
                               {10, 20, 10, 20, 30, 20, 40, 30, 50});
    const MoleculeFrame grouping = groupIntoMolecules(atoms, kUnitMass, kSource);
    ASSERT_EQ(grouping.molecules.size(), 5u);
    const model::ClusterLabels moleculeLabels({2, 1, 2, 4, 4}, 2);
    ASSERT_EQ(moleculeLabels.labels(), (std::vector<std::uint32_t>{1, 0, 1, 2, 2}));
    const model::ClusterLabels atomLabels = expandToAtoms(moleculeLabels, grouping);
    EXPECT_EQ(atomLabels.labels(), (std::vector<std::uint32_t>{1, 0, 1, 0, 1, 0, 2, 1, 2}));
    EXPECT_EQ(atomLabels.sizes(), (std::vector<std::uint32_t>{4, 2}));

    const model::ClusterLabels allVapour(std::vector<std::uint32_t>(5, kIneligible), 2);
    EXPECT_EQ(expandToAtoms(allVapour, grouping).labels(), std::vector<std::uint32_t>(9, 0));
    EXPECT_THROW(expandToAtoms(model::ClusterLabels({0, 0, 0}, 1), grouping), model::Error);
}

TEST(MoleculeGroupingTest, DistanceCriterionOnDimerCentresFindsTheClustersBuiltByHand) {
    // Dimers of two unit-mass atoms 0.9 apart. Their centres: molecules 11-13 a chain 1.0
    // apart; 21-22 0.9 apart through the x face; 31 and 32 far from everything. With a link
    // distance of 1.2 between centres, {11, 12, 13} and {21, 22} are clusters, 31 and 32 vapour.
    const model::Box box = model::Box::orthogonal({0, 0, 0}, {12, 12, 12}, {true, true, true});
    const std::map<std::int64_t, glm::dvec3> centres{
        {11, {2, 2, 2}},   {12, {3, 2, 2}},  {13, {3, 3, 2}}, {21, {11.6, 6, 6}},
        {22, {0.5, 6, 6}}, {31, {6, 10, 3}}, {32, {8, 6, 10}}};
    const std::map<std::int64_t, glm::dvec3> halfBond{
        {11, {0.45, 0, 0}},      {12, {0, 0.45, 0}},     {13, {0, 0, 0.45}},    {21, {0.45, 0, 0}},
        {22, {-0.3, 0.3, 0.15}}, {31, {0.3, 0.3, 0.15}}, {32, {0, 0.3, -0.336}}};
    // Atom order interleaves the molecules; the second atom of each is at centre - halfBond.
    const std::vector<std::int64_t> order{31, 21, 11, 21, 12, 31, 13, 22, 11, 32, 12, 22, 13, 32};
    std::vector<glm::dvec3> positions;
    std::map<std::int64_t, int> seen;
    for (const std::int64_t mol : order) {
        const double side = seen[mol]++ == 0 ? 1.0 : -1.0;
        positions.push_back(box.wrap(centres.at(mol) + side * halfBond.at(mol)));
    }
    const auto atoms = atomsOf(box, positions, order);
    const MoleculeFrame grouping = groupIntoMolecules(atoms, kUnitMass, kSource);
    EXPECT_EQ(grouping.molecules.ids, (std::vector<std::int64_t>{31, 21, 11, 12, 13, 22, 32}));
    for (std::size_t m = 0; m < grouping.molecules.size(); ++m)
        EXPECT_LT(periodicDistance(box, grouping.molecules.positions[m],
                                   centres.at(grouping.molecules.ids[m])),
                  1e-12)
            << grouping.molecules.ids[m];

    const ClusterCriterion& distance = CriterionRegistry::instance().get("distance");
    model::ProgressToken progress;
    const model::ClusterLabels moleculeLabels = distance.label(
        grouping.molecules, kUnitMass, distance.parse("cutoff=1.2"), progress, kSource);
    EXPECT_EQ(moleculeLabels.labels(), (std::vector<std::uint32_t>{0, 1, 2, 2, 2, 1, 0}));
    const model::ClusterLabels atomLabels = expandToAtoms(moleculeLabels, grouping);
    EXPECT_EQ(atomLabels.labels(),
              (std::vector<std::uint32_t>{0, 1, 2, 1, 2, 0, 2, 1, 2, 0, 2, 1, 2, 0}));
    EXPECT_EQ(atomLabels.sizes(), (std::vector<std::uint32_t>{4, 6}));
}
