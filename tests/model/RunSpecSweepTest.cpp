// The sweep grammar on its own: real and integer ranges, rounding to what was written, run
// names and order, and the refusals (step 0, reversed, a third key, no numbers, too many runs).
#include "model/RunSpecSweep.h"

#include "model/data/Error.h"

#include <gtest/gtest.h>

using namespace coalesce::model;

namespace {

// "neighbours" and "min_size" count in integers, every other key is real.
RunSpecSweep::Scale scaleOf(std::string_view key) {
    return key == "neighbours" || key == "min_size" ? RunSpecSweep::Scale::Integer
                                                    : RunSpecSweep::Scale::Real;
}

RunSpecSweep sweepOf(std::string_view text) {
    return RunSpecSweep(RunSpec::parse(text), scaleOf);
}

std::vector<std::string> runTexts(std::string_view text) {
    std::vector<std::string> texts;
    for (const RunSpec& run : sweepOf(text).runs())
        texts.push_back(run.text());
    return texts;
}

// The error the sweep of `text` throws; fails the test when it throws none.
Error refusalOf(std::string_view text) {
    try {
        sweepOf(text);
    } catch (const Error& error) {
        return error;
    }
    ADD_FAILURE() << "no error for '" << text << "'";
    return Error("none");
}

} // namespace

TEST(RunSpecSweepTest, RealRangeIncludesItsEndDespiteRounding) {
    const RunSpecSweep sweep = sweepOf("geometric:cutoff=1.3:1.7:0.05");
    ASSERT_EQ(sweep.axes().size(), 1u);
    EXPECT_EQ(sweep.axes()[0].key, "cutoff");
    EXPECT_EQ(sweep.axes()[0].range, "1.3:1.7:0.05");
    const std::vector<std::string> expected{"1.3",  "1.35", "1.4",  "1.45", "1.5",
                                            "1.55", "1.6",  "1.65", "1.7"};
    EXPECT_EQ(sweep.axes()[0].values, expected);
    EXPECT_EQ(sweep.runCount(), 9u);
}

TEST(RunSpecSweepTest, ValuesKeepTheDecimalsWrittenAndNoMore) {
    EXPECT_EQ(sweepOf("distance:cutoff=0.1:0.3:0.1").axes()[0].values,
              (std::vector<std::string>{"0.1", "0.2", "0.3"}));
    EXPECT_EQ(sweepOf("distance:cutoff=1e-3:3e-3:1e-3").axes()[0].values,
              (std::vector<std::string>{"0.001", "0.002", "0.003"}));
    EXPECT_EQ(sweepOf("distance:cutoff=-0.5:0.5:0.5").axes()[0].values,
              (std::vector<std::string>{"-0.5", "0", "0.5"}));
    // An end between two steps is not reached.
    EXPECT_EQ(sweepOf("distance:cutoff=1:2.05:0.5").axes()[0].values,
              (std::vector<std::string>{"1", "1.5", "2"}));
}

TEST(RunSpecSweepTest, IntegerRangeStepsByOneUnlessGivenAStep) {
    EXPECT_EQ(sweepOf("geometric:neighbours=3:5").axes()[0].values,
              (std::vector<std::string>{"3", "4", "5"}));
    EXPECT_EQ(sweepOf("geometric:neighbours=2:8:3").axes()[0].values,
              (std::vector<std::string>{"2", "5", "8"}));
    EXPECT_EQ(sweepOf("geometric:neighbours=4:4").runCount(), 1u);
}

TEST(RunSpecSweepTest, IntegerRangeEndingNearTheLargestIntegerStopsAtItsEnd) {
    // The step past the last value would overflow std::int64_t.
    EXPECT_EQ(
        sweepOf("geometric:neighbours=9223372036854775800:9223372036854775807:5").axes()[0].values,
        (std::vector<std::string>{"9223372036854775800", "9223372036854775805"}));
    EXPECT_EQ(sweepOf("geometric:neighbours=9223372036854775806:9223372036854775807").runCount(),
              2u);
}

TEST(RunSpecSweepTest, TwoAxesGiveEveryPairTheFirstOutermost) {
    EXPECT_EQ(runTexts("geometric:cutoff=1.4:1.5:0.1,neighbours=3:4,min_size=5"),
              (std::vector<std::string>{
                  "geometric:cutoff=1.4,neighbours=3,min_size=5,name=geometric-cutoff_1.4-"
                  "neighbours_3",
                  "geometric:cutoff=1.4,neighbours=4,min_size=5,name=geometric-cutoff_1.4-"
                  "neighbours_4",
                  "geometric:cutoff=1.5,neighbours=3,min_size=5,name=geometric-cutoff_1.5-"
                  "neighbours_3",
                  "geometric:cutoff=1.5,neighbours=4,min_size=5,name=geometric-cutoff_1.5-"
                  "neighbours_4"}));
}

TEST(RunSpecSweepTest, ExplicitNameIsThePrefixOfEveryRunName) {
    EXPECT_EQ(runTexts("distance:name=tw,cutoff=1.2:1.3:0.1"),
              (std::vector<std::string>{"distance:name=tw-cutoff_1.2,cutoff=1.2",
                                        "distance:name=tw-cutoff_1.3,cutoff=1.3"}));
}

TEST(RunSpecSweepTest, SpecWithoutRangeIsItsOneRunUnchanged) {
    const RunSpecSweep sweep = sweepOf("geometric:cutoff=1.5");
    EXPECT_FALSE(sweep.sweeps());
    EXPECT_EQ(runTexts("geometric:cutoff=1.5"), std::vector<std::string>{"geometric:cutoff=1.5"});
}

TEST(RunSpecSweepTest, ZeroOrNegativeStepIsOutOfRange) {
    for (const char* text :
         {"distance:cutoff=1:2:0", "distance:cutoff=1:2:-0.1", "geometric:neighbours=1:4:0"}) {
        const Error error = refusalOf(text);
        EXPECT_EQ(error.kind(), ErrorKind::OutOfRange) << text;
        EXPECT_NE(error.message().find("step above 0"), std::string::npos) << error.what();
    }
}

TEST(RunSpecSweepTest, ReversedRangeIsOutOfRangeAndNamesSpecAndItem) {
    const Error error = refusalOf("distance:cutoff=1.7:1.3:0.05");
    EXPECT_EQ(error.kind(), ErrorKind::OutOfRange);
    EXPECT_EQ(error.context().field, "cutoff");
    EXPECT_EQ(error.context().value, "1.7:1.3:0.05");
    EXPECT_NE(error.message().find("distance:cutoff=1.7:1.3:0.05"), std::string::npos)
        << error.what();
    EXPECT_NE(error.message().find("ends below its start"), std::string::npos) << error.what();
}

TEST(RunSpecSweepTest, ThirdSweptParameterIsMalformed) {
    const Error error = refusalOf("geometric:cutoff=1:2:1,neighbours=3:4,min_size=2:3");
    EXPECT_EQ(error.kind(), ErrorKind::Malformed);
    EXPECT_EQ(error.context().field, "min_size");
    EXPECT_NE(error.message().find("at most 2"), std::string::npos) << error.what();
}

TEST(RunSpecSweepTest, NonNumericBoundsOrStepsAreMalformed) {
    for (const char* text :
         {"distance:cutoff=a:2:0.1", "distance:cutoff=1:2:x", "distance:cutoff=1:inf:1",
          "distance:cutoff=1:2:0.5:1", "distance:cutoff=1:", "geometric:neighbours=3:4.5",
          "geometric:neighbours=3:5:0.5"})
        EXPECT_EQ(refusalOf(text).kind(), ErrorKind::Malformed) << text;
}

TEST(RunSpecSweepTest, RealRangeWithoutStepIsMalformed) {
    const Error error = refusalOf("distance:cutoff=1.3:1.7");
    EXPECT_EQ(error.kind(), ErrorKind::Malformed);
    EXPECT_NE(error.message().find("needs a step"), std::string::npos) << error.what();
}

TEST(RunSpecSweepTest, TooManyRunsAreRefused) {
    EXPECT_EQ(refusalOf("distance:cutoff=0:1:0.0001").kind(), ErrorKind::OutOfRange);
    EXPECT_EQ(refusalOf("geometric:neighbours=1:9223372036854775807").kind(),
              ErrorKind::OutOfRange);
    // 40 × 40 runs: each axis is fine, their product is not.
    const Error error = refusalOf("geometric:cutoff=1:4.9:0.1,neighbours=1:40");
    EXPECT_EQ(error.kind(), ErrorKind::OutOfRange);
    EXPECT_NE(error.message().find("1000 runs"), std::string::npos) << error.what();
    EXPECT_EQ(sweepOf("distance:cutoff=0.001:1:0.001").runCount(), 1000u);
}

TEST(RunSpecSweepTest, StepFinerThanTheValuesCanBeWrittenIsRefusedNotRepeated) {
    // 1e-16 apart, written to 15 decimals: runs of one name and one value.
    const Error error = refusalOf("distance:cutoff=1:1.000000000000001:0.0000000000000001");
    EXPECT_EQ(error.kind(), ErrorKind::OutOfRange);
    EXPECT_NE(error.message().find("cutoff=1:1.000000000000001:0.0000000000000001"),
              std::string::npos)
        << error.what();
}
