// The run spec syntax shared by CLI, editor and sessions: parsing, run-level keys, canonical
// text that parses back, titles, and errors that list what is valid.
#include "algorithms/ClusterRunRequest.h"

#include "model/data/Error.h"

#include <gtest/gtest.h>

using namespace coalesce;
using namespace coalesce::algorithms;

namespace {

std::string errorOf(std::string_view spec) {
    try {
        ClusterRunRequest::parse(spec);
    } catch (const model::Error& error) {
        return error.what();
    }
    return {};
}

// The kind of error parsing `spec` throws; General when it throws none.
model::ErrorKind kindOf(std::string_view spec) {
    try {
        ClusterRunRequest::parse(spec);
    } catch (const model::Error& error) {
        return error.kind();
    }
    return model::ErrorKind::General;
}

} // namespace

TEST(ClusterRunRequestTest, SpecGivesCriterionParametersNameAndMoleculeFlag) {
    const auto request =
        ClusterRunRequest::parse("geometric:cutoff=1.4, neighbours=5,name=tw,molecules=true");
    EXPECT_EQ(request.criterion->kind(), "geometric");
    EXPECT_DOUBLE_EQ(request.values.real("cutoff"), 1.4);
    EXPECT_EQ(request.values.integer("neighbours"), 5);
    EXPECT_EQ(request.name, "tw");
    EXPECT_TRUE(request.molecules);
}

TEST(ClusterRunRequestTest, KindAloneGivesDefaultsAndTheKindAsName) {
    const auto request = ClusterRunRequest::parse("hill");
    EXPECT_EQ(request.name, "hill");
    EXPECT_FALSE(request.molecules);
    EXPECT_EQ(request.parameterText(), "epsilon=1,sigma=1,rc=2.5,shift=false,mass=,min_size=2");
}

TEST(ClusterRunRequestTest, CanonicalTextParsesBackToTheSameValues) {
    const auto request = ClusterRunRequest::parse("hill:epsilon=1/0.7,sigma=1/1.1,mass=1/2,rc=2.5");
    EXPECT_EQ(request.parameterText(),
              "epsilon=1/0.7,sigma=1/1.1,rc=2.5,shift=false,mass=1/2,min_size=2");
    const auto again = ClusterRunRequest::parse("hill:" + request.parameterText());
    EXPECT_EQ(again.values.perType("sigma"), request.values.perType("sigma"));
    EXPECT_EQ(again.parameterText(), request.parameterText());
    // Shortest round-trip numbers, not 6 significant digits.
    EXPECT_EQ(ClusterRunRequest::parse("distance:cutoff=1.23456789").parameterText(),
              "cutoff=1.23456789,min_size=2");
}

TEST(ClusterRunRequestTest, TitleShowsTheKindAndItsSymbolicParameters) {
    EXPECT_EQ(ClusterRunRequest::parse("geometric:cutoff=1.5,neighbours=4").title(),
              "geometric d=1.5 n≥4");
    EXPECT_EQ(ClusterRunRequest::parse("distance:cutoff=1.2,molecules=true").title(),
              "distance d=1.2 (molecules)");
}

TEST(ClusterRunRequestTest, ErrorKindsSayWhatIsWrongWithTheSpec) {
    EXPECT_EQ(kindOf("voronoi:cutoff=1"), model::ErrorKind::UnknownKey);
    EXPECT_EQ(kindOf("geometric:cut=1.5"), model::ErrorKind::UnknownKey);
    EXPECT_EQ(kindOf("geometric:cutoff=-1"), model::ErrorKind::OutOfRange);
    EXPECT_EQ(kindOf("distance:molecules=maybe"), model::ErrorKind::Malformed);
    EXPECT_EQ(kindOf("distance:name=a,name=b"), model::ErrorKind::Duplicate);
    EXPECT_EQ(kindOf("distance:cutoff=1,cutoff=2"), model::ErrorKind::Duplicate);
    EXPECT_EQ(kindOf(":cutoff=1"), model::ErrorKind::Malformed);
    EXPECT_EQ(kindOf("distance:name=a/b"), model::ErrorKind::Malformed);
}

TEST(ClusterRunRequestTest, AnItemWithoutValueListsEveryValidKey) {
    const std::string bare = errorOf("geometric:cutoff,name=tw");
    EXPECT_NE(bare.find("expected key=value, got 'cutoff'"), std::string::npos) << bare;
    EXPECT_NE(bare.find("name, molecules"), std::string::npos) << bare;
}

TEST(ClusterRunRequestTest, SpacesAndEmptyItemsDoNotChangeTheRun) {
    const auto spaced = ClusterRunRequest::parse(" geometric : cutoff = 1.4 ,, name = tw ,");
    EXPECT_EQ(spaced.criterion->kind(), "geometric");
    EXPECT_EQ(spaced.name, "tw");
    EXPECT_EQ(spaced.parameterText(),
              ClusterRunRequest::parse("geometric:cutoff=1.4,name=tw").parameterText());
}

TEST(ClusterRunRequestTest, ErrorsListTheValidKindsKeysAndRanges) {
    EXPECT_NE(errorOf("voronoi:cutoff=1").find("known criteria: distance, geometric, hill"),
              std::string::npos);
    const std::string unknownKey = errorOf("geometric:cut=1.5");
    EXPECT_NE(unknownKey.find("valid keys:"), std::string::npos) << unknownKey;
    EXPECT_NE(unknownKey.find("cutoff"), std::string::npos) << unknownKey;
    EXPECT_NE(unknownKey.find("name, molecules"), std::string::npos) << unknownKey;
    EXPECT_NE(errorOf("geometric:cutoff=-1").find("outside its range"), std::string::npos);
    EXPECT_NE(errorOf("distance:molecules=maybe").find("molecules"), std::string::npos);
    EXPECT_NE(errorOf("distance:name=a,name=b").find("given twice"), std::string::npos);
}

TEST(ClusterRunRequestTest, NamesMustBeUsableAsFolderNames) {
    EXPECT_NO_THROW(ClusterRunRequest::parse("distance:name=tw-1.5_b"));
    for (const char* bad : {"distance:name=", "distance:name=../x", "distance:name=a/b",
                            "distance:name=.hidden", "distance:name=a b"})
        EXPECT_NE(errorOf(bad).find("run name"), std::string::npos) << bad;
}

TEST(ClusterRunRequestTest, SweepExpandsIntoRunsEqualToTheirSpecsAlone) {
    const std::vector<ClusterRunRequest> runs =
        ClusterRunRequest::expand("geometric:cutoff=1.3:1.4:0.05,neighbours=3:4,min_size=3");
    ASSERT_EQ(runs.size(), 6u);
    const auto alone =
        ClusterRunRequest::parse("geometric:cutoff=1.35,neighbours=4,min_size=3,name=x");
    EXPECT_EQ(runs[3].name, "geometric-cutoff_1.35-neighbours_4");
    EXPECT_EQ(runs[3].parameterText(), alone.parameterText());
    // Bit for bit the cut-off of a run asked for alone, so that labels agree exactly.
    EXPECT_EQ(runs[3].values.real("cutoff"), alone.values.real("cutoff"));
    EXPECT_EQ(runs[0].name, "geometric-cutoff_1.3-neighbours_3");
    EXPECT_EQ(runs[5].name, "geometric-cutoff_1.4-neighbours_4");
}

TEST(ClusterRunRequestTest, SpecWithoutSweepExpandsIntoItself) {
    const std::vector<ClusterRunRequest> runs = ClusterRunRequest::expand("distance:cutoff=1.2");
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].name, "distance");
    EXPECT_DOUBLE_EQ(runs[0].values.real("cutoff"), 1.2);
}

TEST(ClusterRunRequestTest, IntegerParameterSweepsWithoutStepRealOneDoesNot) {
    EXPECT_EQ(ClusterRunRequest::expand("geometric:neighbours=3:5").size(), 3u);
    EXPECT_EQ(ClusterRunRequest::expand("hill:rc=2:3:0.5").size(), 3u);
    try {
        ClusterRunRequest::expand("hill:rc=2:3");
        FAIL() << "a real range without a step was taken";
    } catch (const model::Error& error) {
        EXPECT_EQ(error.kind(), model::ErrorKind::Malformed);
    }
}

TEST(ClusterRunRequestTest, SweepOfNonNumericOrUnknownParameterIsRefused) {
    const auto kindOfExpansion = [](std::string_view spec) {
        try {
            ClusterRunRequest::expand(spec);
        } catch (const model::Error& error) {
            return error.kind();
        }
        return model::ErrorKind::General;
    };
    EXPECT_EQ(kindOfExpansion("hill:shift=0:1"), model::ErrorKind::Malformed);
    EXPECT_EQ(kindOfExpansion("hill:mass=1:2:1"), model::ErrorKind::Malformed);
    EXPECT_EQ(kindOfExpansion("geometric:molecules=0:1"), model::ErrorKind::Malformed);
    EXPECT_EQ(kindOfExpansion("geometric:radius=1:2:1"), model::ErrorKind::UnknownKey);
    EXPECT_EQ(kindOfExpansion("nosuch:cutoff=1:2:1"), model::ErrorKind::UnknownKey);
}

TEST(ClusterRunRequestTest, SweptValueOutsideTheParameterRangeIsRefusedByItsRun) {
    try {
        ClusterRunRequest::expand("geometric:neighbours=0:2");
        FAIL() << "neighbours=0 was taken";
    } catch (const model::Error& error) {
        EXPECT_EQ(error.kind(), model::ErrorKind::OutOfRange);
    }
}

TEST(ClusterRunRequestTest, SweepRunNamesTooLongForAFolderAreRefused) {
    EXPECT_EQ(kindOf("distance:name=" + std::string(60, 'a') + "-cutoff_1.2"),
              model::ErrorKind::Malformed);
    try {
        ClusterRunRequest::expand("distance:name=" + std::string(60, 'a') + ",cutoff=1:2:1");
        FAIL() << "a 71-character name was taken";
    } catch (const model::Error& error) {
        EXPECT_EQ(error.context().field, "name");
    }
}
