#include "model/TypeDefaults.h"

#include <QSettings>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using coalesce::model::LengthUnit;
using coalesce::model::ParticleType;
using coalesce::model::ParticleTypes;
using coalesce::model::TypeDefaults;

namespace {

class TypeDefaultsTest : public ::testing::Test {
protected:
    QTemporaryDir directory;
    QString file() const { return directory.filePath("defaults.ini"); }
};

} // namespace

TEST_F(TypeDefaultsTest, ARememberedTypeIsFoundAgainInALaterSession) {
    const ParticleType argon{"Ar", 0.9, {0.25f, 0.5f, 0.75f}, 39.9};
    TypeDefaults(file()).remember(argon, LengthUnit::Angstrom);
    const TypeDefaults later(file());
    EXPECT_EQ(later.find(ParticleTypes::defaultsFor("Ar", 0), LengthUnit::Angstrom), argon);
    EXPECT_FALSE(later.find(ParticleTypes::defaultsFor("Kr", 0), LengthUnit::Angstrom).has_value());
}

TEST_F(TypeDefaultsTest, NamesWithSettingsSeparatorsStayApart) {
    TypeDefaults defaults(file());
    defaults.remember({"a/b", 1.0, {1.0f, 0.0f, 0.0f}, 1.0}, LengthUnit::Sigma);
    defaults.remember({"a", 2.0, {0.0f, 1.0f, 0.0f}, 1.0}, LengthUnit::Sigma);
    const auto find = [&](const char* name) {
        return defaults.find(ParticleTypes::defaultsFor(name, 0), LengthUnit::Sigma);
    };
    EXPECT_DOUBLE_EQ(find("a/b")->radius, 1.0);
    EXPECT_DOUBLE_EQ(find("a")->radius, 2.0);
    defaults.forget("a");
    EXPECT_FALSE(find("a").has_value());
    EXPECT_TRUE(find("a/b").has_value());
}

TEST_F(TypeDefaultsTest, ADamagedEntryIsIgnored) {
    TypeDefaults(file()).remember({"Ar", 0.9, {0.25f, 0.5f, 0.75f}, 39.9}, LengthUnit::Angstrom);
    const ParticleType argon = ParticleTypes::defaultsFor("Ar", 0);
    {
        QSettings raw(file(), QSettings::IniFormat);
        raw.setValue("typeDefaults/Ar/lengthUnit", "furlong");
    }
    EXPECT_FALSE(TypeDefaults(file()).find(argon, LengthUnit::Angstrom).has_value());
    {
        QSettings raw(file(), QSettings::IniFormat);
        raw.setValue("typeDefaults/Ar/lengthUnit", "angstrom");
        raw.setValue("typeDefaults/Ar/radius", "-3");
    }
    EXPECT_FALSE(TypeDefaults(file()).find(argon, LengthUnit::Angstrom).has_value());
}

TEST_F(TypeDefaultsTest, ApplyingReplacesOnlyTheRememberedTypes) {
    TypeDefaults defaults(file());
    const ParticleType one{"1", 0.3, {0.1f, 0.2f, 0.3f}, 2.0};
    defaults.remember(one, LengthUnit::Sigma);
    ParticleTypes types(LengthUnit::Sigma);
    types.ensure("1");
    types.ensure("2");
    defaults.applyTo(types);
    EXPECT_EQ(types[0], one);
    EXPECT_EQ(types[1], ParticleTypes::defaultsFor("2", 1, LengthUnit::Sigma));
}

TEST_F(TypeDefaultsTest, ARadiusRememberedInNanometresIsConvertedForAnAngstromFile) {
    const ParticleType oxygen{"OW", 0.2, {0.9f, 0.1f, 0.1f}, 16.0};
    TypeDefaults(file()).remember(oxygen, LengthUnit::Nanometre);
    const TypeDefaults later(file());
    ParticleTypes inAngstrom(LengthUnit::Angstrom);
    inAngstrom.ensure("OW", "O");
    later.applyTo(inAngstrom);
    EXPECT_DOUBLE_EQ(inAngstrom[0].radius, 2.0);
    EXPECT_EQ(inAngstrom[0].colour, oxygen.colour);
    ParticleTypes inNanometres(LengthUnit::Nanometre);
    inNanometres.ensure("OW", "O");
    later.applyTo(inNanometres);
    EXPECT_EQ(inNanometres[0], oxygen);
}

TEST_F(TypeDefaultsTest, ARadiusInSigmaIsNotAppliedToAPhysicalUnitButColourAndMassAre) {
    TypeDefaults(file()).remember({"C", 0.4, {0.0f, 0.0f, 1.0f}, 2.0}, LengthUnit::Sigma);
    ParticleTypes types(LengthUnit::Nanometre);
    types.ensure("C");
    TypeDefaults(file()).applyTo(types);
    EXPECT_DOUBLE_EQ(types[0].radius, 0.17); // carbon's built-in radius, in nm
    EXPECT_EQ(types[0].colour, glm::vec3(0.0f, 0.0f, 1.0f));
    EXPECT_DOUBLE_EQ(types[0].mass, 2.0);
}

TEST_F(TypeDefaultsTest, AnEntryFromBeforeUnitsAppliesAsWritten) {
    {
        QSettings raw(file(), QSettings::IniFormat);
        raw.setValue("typeDefaults/OW/radius", 0.3);
        raw.setValue("typeDefaults/OW/colour", QVariantList{0.5, 0.5, 0.5});
        raw.setValue("typeDefaults/OW/mass", 18.0);
    }
    ParticleTypes types(LengthUnit::Nanometre);
    types.ensure("OW", "O");
    TypeDefaults(file()).applyTo(types);
    EXPECT_DOUBLE_EQ(types[0].radius, 0.3);
    EXPECT_DOUBLE_EQ(types[0].mass, 18.0);
}
