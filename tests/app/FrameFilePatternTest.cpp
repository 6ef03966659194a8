#include "app/FrameFilePattern.h"

#include "model/data/Error.h"

#include <gtest/gtest.h>
#include <string>

using coalesce::app::FrameFilePattern;

namespace {

std::string errorOf(const std::string& pattern) {
    try {
        FrameFilePattern{pattern};
    } catch (const coalesce::model::Error& e) {
        return e.what();
    }
    return {};
}

} // namespace

TEST(FrameFilePattern, TheRunOfHashesBecomesTheZeroPaddedFrameNumber) {
    const FrameFilePattern pattern("out/frame_####.png");
    EXPECT_EQ(pattern.fileFor(7), "out/frame_0007.png");
    EXPECT_EQ(pattern.fileFor(1234), "out/frame_1234.png");
    EXPECT_EQ(pattern.fileFor(123456), "out/frame_123456.png"); // longer numbers keep digits
}

TEST(FrameFilePattern, TheRunMayStartOrEndTheName) {
    EXPECT_EQ(FrameFilePattern("#.tif").fileFor(3), "3.tif");
    EXPECT_EQ(FrameFilePattern("images/shot##").fileFor(5), "images/shot05");
}

TEST(FrameFilePattern, NoRunOrTwoRunsAreRefusedNamingThePattern) {
    EXPECT_EQ(errorOf("frame.png"), "frame.png: an image sequence needs a run of '#' in the file "
                                    "name for the frame number, e.g. frame_####.png");
    EXPECT_EQ(
        errorOf("run#_##.png"),
        "run#_##.png: the file name has more than one run of '#'; one gives the frame number");
    EXPECT_EQ(errorOf("f_###.png"), "");
}
