// The run-spec grammar on its own: kind and items, spaces, empty items, missing kinds,
// repeated keys, names with odd characters, editing and formatting back.
#include "model/RunSpec.h"

#include "model/data/Error.h"

#include <gtest/gtest.h>

using namespace coalesce::model;

namespace {

// The error parse() throws for `text`; fails the test when it throws none.
Error refusalOf(std::string_view text) {
    try {
        RunSpec::parse(text);
    } catch (const Error& error) {
        return error;
    }
    ADD_FAILURE() << "no error for '" << text << "'";
    return Error("none");
}

} // namespace

TEST(RunSpecTest, SpecSplitsIntoTheKindAndItsItemsInOrder) {
    const RunSpec spec = RunSpec::parse("geometric:cutoff=1.5,neighbours=4,name=tw");
    EXPECT_EQ(spec.kind(), "geometric");
    const std::vector<RunSpecItem> expected{{"cutoff", "1.5"}, {"neighbours", "4"}, {"name", "tw"}};
    EXPECT_EQ(spec.items(), expected);
    EXPECT_EQ(spec.find("neighbours"), "4");
    EXPECT_FALSE(spec.find("shift").has_value());
}

TEST(RunSpecTest, SpacesAroundKindKeysAndValuesAreDropped) {
    const RunSpec spec = RunSpec::parse(" geometric :\tcutoff = 1.5 , name = tw ");
    EXPECT_EQ(spec.kind(), "geometric");
    EXPECT_EQ(spec.text(), "geometric:cutoff=1.5,name=tw");
}

TEST(RunSpecTest, EmptyItemsAreSkipped) {
    EXPECT_EQ(RunSpec::parse("distance:,cutoff=1.2,, ,name=d,").text(),
              "distance:cutoff=1.2,name=d");
}

TEST(RunSpecTest, KindAloneOrWithAColonHasNoItems) {
    EXPECT_TRUE(RunSpec::parse("hill").items().empty());
    EXPECT_TRUE(RunSpec::parse("hill:").items().empty());
    EXPECT_EQ(RunSpec::parse("hill").text(), "hill:");
}

TEST(RunSpecTest, MissingKindIsMalformedAndNamesTheSpec) {
    for (const char* text :
         {":cutoff=1.5", "  :cutoff=1.5", "", "cutoff=1.5", "cutoff=1.5,name=x"}) {
        const Error error = refusalOf(text);
        EXPECT_EQ(error.kind(), ErrorKind::Malformed) << text;
        EXPECT_EQ(error.context().field, "criterion") << text;
        EXPECT_NE(error.message().find("names no criterion kind"), std::string::npos)
            << error.what();
    }
    EXPECT_NE(refusalOf(":cutoff=1.5").message().find("':cutoff=1.5'"), std::string::npos);
}

TEST(RunSpecTest, RepeatedKeyIsRefusedNamingTheSpecAndTheItem) {
    const Error error = refusalOf("geometric:name=a,cutoff=1,name=b");
    EXPECT_EQ(error.kind(), ErrorKind::Duplicate);
    EXPECT_EQ(error.context().field, "name");
    EXPECT_EQ(error.context().value, "name=b");
    EXPECT_NE(error.message().find("'geometric:name=a,cutoff=1,name=b'"), std::string::npos)
        << error.what();
    EXPECT_NE(error.message().find("given twice"), std::string::npos) << error.what();
}

TEST(RunSpecTest, NameWithOddCharactersIsKeptAsWritten) {
    // Whether a name can name a folder is the run's rule, not the grammar's.
    EXPECT_EQ(RunSpec::parse("distance:name=a:b").find("name"), "a:b");
    EXPECT_EQ(RunSpec::parse("distance:name==x").find("name"), "=x");
    EXPECT_EQ(RunSpec::parse("distance:name=").find("name"), "");
    EXPECT_EQ(RunSpec::parse("distance:name=tw ü/../x").find("name"), "tw ü/../x");
    const RunSpec spec = RunSpec::parse("distance:name=a b.c-d_e");
    EXPECT_EQ(RunSpec::parse(spec.text()).find("name"), "a b.c-d_e");
}

TEST(RunSpecTest, ItemWithoutEqualsIsKeptForTheParameterParserToReport) {
    const RunSpec spec = RunSpec::parse("geometric:cutoff,name=tw");
    ASSERT_EQ(spec.items().size(), 2u);
    EXPECT_FALSE(spec.items()[0].hasValue);
    EXPECT_FALSE(spec.find("cutoff").has_value());
    EXPECT_EQ(spec.itemText(), "cutoff,name=tw");
}

TEST(RunSpecTest, SetReplacesWhereTheItemStandsOrAppends) {
    RunSpec spec = RunSpec::parse("geometric:name=a,cutoff=1");
    spec.set("name", "b");
    spec.set("neighbours", "5");
    EXPECT_EQ(spec.text(), "geometric:name=b,cutoff=1,neighbours=5");
}

TEST(RunSpecTest, TakeRemovesTheItemAndReturnsItsValue) {
    RunSpec spec = RunSpec::parse("geometric:cutoff=1,name=a,neighbours=4");
    EXPECT_EQ(spec.take("name"), "a");
    EXPECT_FALSE(spec.take("name").has_value());
    EXPECT_EQ(spec.itemText(), "cutoff=1,neighbours=4");
}

TEST(RunSpecTest, ItemsAppendedFromTextMayNotRepeatAKey) {
    RunSpec spec("distance", "cutoff=1.2");
    spec.append("molecules=true");
    EXPECT_EQ(spec.text(), "distance:cutoff=1.2,molecules=true");
    try {
        spec.append("cutoff=2");
        FAIL() << "no error";
    } catch (const Error& error) {
        EXPECT_EQ(error.kind(), ErrorKind::Duplicate);
        EXPECT_EQ(error.context().field, "cutoff");
    }
}

TEST(RunSpecTest, TextParsesBackToTheSameSpec) {
    const RunSpec spec = RunSpec::parse("hill:epsilon=1/0.7, shift=true,mass=,name=h");
    const RunSpec again = RunSpec::parse(spec.text());
    EXPECT_EQ(again.kind(), spec.kind());
    EXPECT_EQ(again.items(), spec.items());
}
