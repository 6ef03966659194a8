#include "model/io/ElementGuess.h"

#include <gtest/gtest.h>

using coalesce::model::io::guessElement;
using coalesce::model::io::typeNameOf;

TEST(ElementGuess, WaterAtomsAreOxygenHydrogenOrAVirtualSite) {
    EXPECT_EQ(guessElement("OW", "SOL"), "O");
    EXPECT_EQ(guessElement("HW1", "SOL"), "H");
    EXPECT_EQ(guessElement("HW2", "SOL"), "H");
    EXPECT_EQ(guessElement("MW", "SOL"), "");
    EXPECT_EQ(guessElement("OH2", "TIP3"), "O");
    EXPECT_EQ(guessElement("H1", "HOH"), "H");
    EXPECT_EQ(guessElement("LP1", "TIP5"), "");
    EXPECT_EQ(guessElement("OW", "XYZ"), "O"); // the atom name alone says water
}

TEST(ElementGuess, CAlphaOfAnAminoAcidIsCarbonButCalciumResiduesAreCalcium) {
    EXPECT_EQ(guessElement("CA", "ALA"), "C");
    EXPECT_EQ(guessElement("CA", "CA"), "Ca");
    EXPECT_EQ(guessElement("CAL", "CAL"), "Ca");
    EXPECT_EQ(guessElement("CA", "CAL"), "Ca");
}

TEST(ElementGuess, IonsAreKnownByTheirResidueName) {
    EXPECT_EQ(guessElement("NA", "NA"), "Na");
    EXPECT_EQ(guessElement("SOD", "SOD"), "Na");
    EXPECT_EQ(guessElement("Na+", "Na+"), "Na");
    EXPECT_EQ(guessElement("CL", "CL"), "Cl");
    EXPECT_EQ(guessElement("CLA", "CLA"), "Cl");
    EXPECT_EQ(guessElement("K", "K"), "K");
    EXPECT_EQ(guessElement("POT", "POT"), "K");
    EXPECT_EQ(guessElement("MG", "MG"), "Mg");
    EXPECT_EQ(guessElement("ZN", "ZN"), "Zn");
    EXPECT_EQ(guessElement("AR", "AR"), "Ar");
}

TEST(ElementGuess, AnIonResidueNamesOnlyTheAtomsThatAreThatIon) {
    // CLA is CHARMM's chloride and also the PDB's chlorophyll a, whose Mg and ring
    // nitrogen NA are neither chloride nor sodium.
    EXPECT_EQ(guessElement("CLA", "CLA"), "Cl");
    EXPECT_EQ(guessElement("MG", "CLA"), "Mg");
    EXPECT_EQ(guessElement("NA", "CLA"), "N");
}

TEST(ElementGuess, PdbBranchLettersAfterOrganicElementsAreNotPartOfTheSymbol) {
    EXPECT_EQ(guessElement("CB", "ALA"), "C");
    EXPECT_EQ(guessElement("NE2", "GLN"), "N");
    EXPECT_EQ(guessElement("HE21", "GLN"), "H");
    EXPECT_EQ(guessElement("HG", "SER"), "H");
    EXPECT_EQ(guessElement("OD1", "ASP"), "O");
    EXPECT_EQ(guessElement("SD", "MET"), "S");
    EXPECT_EQ(guessElement("NA", "HEM"), "N"); // haem ring nitrogen A, not sodium
    EXPECT_EQ(guessElement("1HB", "ALA"), "H");
    EXPECT_EQ(guessElement("C4'", "DA"), "C");
}

TEST(ElementGuess, UnambiguousTwoLetterElementsAreKeptInLigands) {
    EXPECT_EQ(guessElement("CL1", "LIG"), "Cl");
    EXPECT_EQ(guessElement("BR", "LIG"), "Br");
    EXPECT_EQ(guessElement("FE", "HEM"), "Fe");
    EXPECT_EQ(guessElement("MG", "BCL"), "Mg");
    EXPECT_EQ(guessElement("CN1", "LIG"), "C"); // "Cn" is no element Coalesce knows
}

TEST(ElementGuess, NamesWithoutAnElementGiveNone) {
    EXPECT_EQ(guessElement("", "ALA"), "");
    EXPECT_EQ(guessElement("123", "LIG"), "");
    EXPECT_EQ(guessElement("X1", "LIG"), "");
}

TEST(ElementGuess, TypeNamesSayTheElementOnlyWhereTheNameAloneWouldMislead) {
    EXPECT_EQ(typeNameOf("CA", "C"), "CA");
    EXPECT_EQ(typeNameOf("CA", "Ca"), "CA (Ca)");
    EXPECT_EQ(typeNameOf("NA", "Na"), "NA (Na)");
    EXPECT_EQ(typeNameOf("CL", "Cl"), "CL");
    EXPECT_EQ(typeNameOf("OW", "O"), "OW");
    EXPECT_EQ(typeNameOf("MW", ""), "MW");
}
