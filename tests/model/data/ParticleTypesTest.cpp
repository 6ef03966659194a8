#include "model/data/ParticleTypes.h"

#include <gtest/gtest.h>

using coalesce::model::ParticleTypes;

TEST(ParticleTypes, ElementNamesGetElementDefaults) {
    const auto argon = ParticleTypes::defaultsFor("Ar", 0);
    EXPECT_DOUBLE_EQ(argon.mass, 39.948);
    EXPECT_DOUBLE_EQ(argon.radius, 1.88);
}

TEST(ParticleTypes, NumberedTypesGetReducedUnitsAndDistinctColours) {
    const auto one = ParticleTypes::defaultsFor("1", 0);
    const auto two = ParticleTypes::defaultsFor("2", 1);
    EXPECT_DOUBLE_EQ(one.mass, 1.0);
    EXPECT_DOUBLE_EQ(one.radius, 0.5);
    EXPECT_NE(one.colour, two.colour);
}

TEST(ParticleTypes, EnsureAddsOnceAndEditsStick) {
    ParticleTypes types;
    EXPECT_EQ(types.ensure("1"), 0u);
    EXPECT_EQ(types.ensure("2"), 1u);
    EXPECT_EQ(types.ensure("1"), 0u);
    auto edited = types[1];
    edited.radius = 0.75;
    types.set(1, edited);
    EXPECT_DOUBLE_EQ(types[*types.find("2")].radius, 0.75);
    EXPECT_FALSE(types.find("3").has_value());
}

TEST(ParticleTypes, ElementRadiiAreScaledIntoTheLengthUnit) {
    using coalesce::model::LengthUnit;
    EXPECT_DOUBLE_EQ(ParticleTypes::defaultsFor("C", 0, LengthUnit::Nanometre).radius, 0.17);
    EXPECT_DOUBLE_EQ(ParticleTypes::defaultsFor("C", 0, LengthUnit::Angstrom).radius, 1.7);
    // σ and "as written" have no fixed size in Å: the table's numbers are used as they are.
    EXPECT_DOUBLE_EQ(ParticleTypes::defaultsFor("C", 0, LengthUnit::Sigma).radius, 1.7);
}

TEST(ParticleTypes, TheReadersElementGuessGivesANonSymbolNameElementDefaults) {
    using coalesce::model::LengthUnit;
    const auto oxygen = ParticleTypes::defaultsFor("OW", 0, LengthUnit::Nanometre, "O");
    EXPECT_EQ(oxygen.name, "OW");
    EXPECT_DOUBLE_EQ(oxygen.radius, 0.152);
    EXPECT_DOUBLE_EQ(oxygen.mass, 15.999);
    EXPECT_EQ(oxygen.colour, glm::vec3(1.00f, 0.05f, 0.05f)); // CPK red
    const auto calcium = ParticleTypes::defaultsFor("CA (Ca)", 0, LengthUnit::Nanometre, "Ca");
    EXPECT_DOUBLE_EQ(calcium.mass, 40.078);
}

TEST(ParticleTypes, UnknownElementsInAPhysicalUnitAreAtomSized) {
    using coalesce::model::LengthUnit;
    const auto virtualSite = ParticleTypes::defaultsFor("MW", 0, LengthUnit::Nanometre, "");
    EXPECT_DOUBLE_EQ(virtualSite.radius, 0.15);
    EXPECT_DOUBLE_EQ(ParticleTypes::defaultsFor("X", 0, LengthUnit::Angstrom).radius, 1.5);
}

TEST(ParticleTypes, BuiltInDefaultKeepsTheElementAndUnitAfterAnEdit) {
    using coalesce::model::LengthUnit;
    ParticleTypes types(LengthUnit::Nanometre);
    const std::size_t ow = types.ensure("OW", "O");
    auto edited = types[ow];
    edited.radius = 0.5;
    edited.colour = glm::vec3(0.0f, 1.0f, 0.0f);
    types.set(ow, edited);
    EXPECT_EQ(types.builtInDefault(ow),
              ParticleTypes::defaultsFor("OW", 0, LengthUnit::Nanometre, "O"));
    EXPECT_EQ(types.element(ow), "O");
    EXPECT_EQ(types.lengthUnit(), LengthUnit::Nanometre);
}

TEST(ParticleTypes, TheElementTableCoversBiomolecularIonsAndNobleGases) {
    for (const char* symbol : {"H",  "C",  "N",  "O",  "F", "Na", "Mg", "P",  "S",  "Cl", "K",
                               "Ca", "Fe", "Zn", "Br", "I", "He", "Ne", "Ar", "Kr", "Xe", "Rn"}) {
        const auto type = ParticleTypes::defaultsFor(symbol, 0);
        EXPECT_GT(type.mass, 1.0 - 0.01) << symbol;
        EXPECT_GT(type.radius, 1.0) << symbol;
    }
    EXPECT_EQ(ParticleTypes::defaultsFor("S", 0).colour, glm::vec3(1.00f, 1.00f, 0.19f)); // yellow
    EXPECT_EQ(ParticleTypes::defaultsFor("N", 0).colour, glm::vec3(0.19f, 0.31f, 0.97f)); // blue
}
