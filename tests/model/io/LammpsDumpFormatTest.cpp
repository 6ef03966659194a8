#include "model/io/LammpsDumpFormat.h"

#include "model/data/Error.h"
#include "model/data/ParticleShapes.h"
#include "model/io/FormatRegistry.h"
#include "model/io/IndexedFrameSource.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>
#include <zlib.h>

namespace coalesce::model::io {
namespace {

namespace fs = std::filesystem;

const std::string kData = COALESCE_TEST_DATA_DIR;
const std::string kPeers = kData + "/peer-samples/lammps/";

// A trajectory opened with the LAMMPS format alone (the opener, .gz handling and the index
// cache are tested elsewhere).
struct Opened {
    std::shared_ptr<RandomAccessFile> file;
    FrameIndex index;
    std::shared_ptr<IndexedFrameSource> source;

    std::shared_ptr<const ParticleFrame> frame(std::size_t i) const { return source->readFrame(i); }
};

Opened openDump(const fs::path& path, const std::string& displayName,
                const LammpsDumpFormat& format = lammpsDumpFormat()) {
    Opened opened;
    opened.file = std::make_shared<RandomAccessFile>(path.string());
    ProgressToken progress;
    format.index(*opened.file, displayName, opened.index, progress);
    opened.source =
        std::make_shared<IndexedFrameSource>(opened.file, displayName, opened.index, format);
    return opened;
}

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// A private directory per test for written and inflated files.
class LammpsDumpFormatTest : public ::testing::Test {
protected:
    void SetUp() override {
        std::string pattern = (fs::temp_directory_path() / "coalesce-lammps-XXXXXX").string();
        ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
        dir_ = pattern;
    }
    void TearDown() override { fs::remove_all(dir_); }

    fs::path write(const std::string& name, std::string_view text) const {
        const fs::path path = dir_ / name;
        std::ofstream(path, std::ios::binary).write(text.data(), std::streamsize(text.size()));
        return path;
    }
    void append(const fs::path& path, std::string_view text) const {
        std::ofstream(path, std::ios::binary | std::ios::app)
            .write(text.data(), std::streamsize(text.size()));
    }

    // Inflates a .gz test file, as the opener does for users.
    fs::path inflate(const std::string& gzPath) const {
        gzFile in = gzopen(gzPath.c_str(), "rb");
        EXPECT_NE(in, nullptr) << gzPath;
        std::string text;
        char buffer[1 << 16];
        for (int got; in && (got = gzread(in, buffer, sizeof buffer)) > 0;)
            text.append(buffer, std::size_t(got));
        if (in)
            gzclose(in);
        return write(fs::path(gzPath).stem().string(), text);
    }

    // Opens a text written into the test's directory; messages name `name`.
    Opened openText(const std::string& name, std::string_view text,
                    const LammpsDumpFormat& format = lammpsDumpFormat()) const {
        return openDump(write(name, text), name, format);
    }

    fs::path dir_;
};

// One frame of a dump: the header for `rows.size()` atoms (or `count`) and the rows.
std::string frame(const std::vector<std::string>& rows, std::string columns = "id type x y z",
                  std::int64_t timestep = 0, std::string count = "",
                  std::string bounds = "pp pp pp\n0 10\n0 10\n0 10") {
    std::string text = "ITEM: TIMESTEP\n" + std::to_string(timestep) + "\nITEM: NUMBER OF ATOMS\n" +
                       (count.empty() ? std::to_string(rows.size()) : count) +
                       "\nITEM: BOX BOUNDS " + bounds + "\nITEM: ATOMS " + columns + "\n";
    for (const std::string& row : rows)
        text += row + "\n";
    return text;
}

const std::vector<std::string> kThreeRows{"1 1 1.5 2.5 3.5", "2 1 4.5 5.5 6.5", "3 2 7.5 8.5 9.5"};

// ---------------------------------------------------------------------------------------------
// The dev-small trajectory: a real LAMMPS run, values checked against `zcat traj.dump.gz`.

class LammpsDumpDevSmallTest : public LammpsDumpFormatTest {
protected:
    void SetUp() override {
        LammpsDumpFormatTest::SetUp();
        opened_ = openDump(inflate(kData + "/dev-small/traj.dump.gz"), "traj.dump.gz");
    }
    Opened opened_;
};

TEST_F(LammpsDumpDevSmallTest, Has101FramesOf4096AtomsEvery1600Steps) {
    ASSERT_EQ(opened_.source->frameCount(), 101u);
    EXPECT_FALSE(opened_.index.trailingProblem);
    for (std::size_t i = 0; i < 101; ++i) {
        EXPECT_EQ(opened_.source->timestep(i), std::int64_t(1600 * i));
        EXPECT_EQ(opened_.source->particleCount(i), 4096u);
        EXPECT_EQ(opened_.index.frames[i].firstLine, 1 + 4105 * i);
    }
    EXPECT_EQ(opened_.index.indexedBytes, opened_.file->size());
    EXPECT_EQ(opened_.index.indexedLines, 101u * 4105u);
}

TEST_F(LammpsDumpDevSmallTest, FirstFrameHoldsTheFileValues) {
    const auto f = opened_.frame(0);
    ASSERT_EQ(f->size(), 4096u);
    EXPECT_EQ(f->timestep, 0);
    const double l = 4.6784283811405857e+01;
    EXPECT_EQ(f->box.origin(), glm::dvec3(0.0));
    EXPECT_EQ(f->box.cell(), glm::dmat3(l, 0, 0, 0, l, 0, 0, 0, l));
    EXPECT_EQ(f->box.periodicity(), (std::array<bool, 3>{true, true, true}));
    EXPECT_EQ(f->typeNames, std::vector<std::string>{"1"});
    EXPECT_TRUE(f->hasVelocities());
    EXPECT_TRUE(f->hasImageFlags());
    EXPECT_FALSE(f->hasMoleculeIds());
    EXPECT_TRUE(f->columns.empty());
    // 1 1 39.72992 15.12577 43.20760 -1.42569 -1.16628 -0.04412 -1 0 -1
    EXPECT_EQ(f->ids[0], 1);
    EXPECT_EQ(f->positions[0], glm::dvec3(39.72992, 15.12577, 43.20760));
    EXPECT_EQ(f->velocities[0], glm::dvec3(-1.42569, -1.16628, -0.04412));
    EXPECT_EQ(f->imageFlags[0], glm::ivec3(-1, 0, -1));
    // 2048 1 39.02618 29.27612 18.08306 0.81426 -0.13665 -1.99676 0 0 0
    EXPECT_EQ(f->ids[2047], 2048);
    EXPECT_EQ(f->positions[2047], glm::dvec3(39.02618, 29.27612, 18.08306));
    EXPECT_EQ(f->velocities[2047], glm::dvec3(0.81426, -0.13665, -1.99676));
    // 4096 1 37.19208 2.94760 45.71470 -1.58180 0.85035 -0.41792 0 1 0
    EXPECT_EQ(f->ids[4095], 4096);
    EXPECT_EQ(f->positions[4095], glm::dvec3(37.19208, 2.94760, 45.71470));
    EXPECT_EQ(f->velocities[4095], glm::dvec3(-1.58180, 0.85035, -0.41792));
    EXPECT_EQ(f->imageFlags[4095], glm::ivec3(0, 1, 0));
}

TEST_F(LammpsDumpDevSmallTest, LastFrameHoldsTheFileValues) {
    const auto f = opened_.frame(100);
    ASSERT_EQ(f->size(), 4096u);
    EXPECT_EQ(f->timestep, 160000);
    // 1 1 25.68084 45.59511 28.43484 -1.22356 -1.04628 0.13421 -2 -1 0
    EXPECT_EQ(f->ids[0], 1);
    EXPECT_EQ(f->positions[0], glm::dvec3(25.68084, 45.59511, 28.43484));
    EXPECT_EQ(f->velocities[0], glm::dvec3(-1.22356, -1.04628, 0.13421));
    EXPECT_EQ(f->imageFlags[0], glm::ivec3(-2, -1, 0));
    // 2048 1 22.65195 46.01403 17.36923 -0.93158 -0.25518 -0.07922 0 -1 0
    EXPECT_EQ(f->positions[2047], glm::dvec3(22.65195, 46.01403, 17.36923));
    EXPECT_EQ(f->imageFlags[2047], glm::ivec3(0, -1, 0));
    // 4096 1 21.34493 20.04187 7.44695 1.40353 -0.57339 -0.66507 -1 0 1
    EXPECT_EQ(f->ids[4095], 4096);
    EXPECT_EQ(f->positions[4095], glm::dvec3(21.34493, 20.04187, 7.44695));
    EXPECT_EQ(f->velocities[4095], glm::dvec3(1.40353, -0.57339, -0.66507));
    EXPECT_EQ(f->imageFlags[4095], glm::ivec3(-1, 0, 1));
}

TEST_F(LammpsDumpDevSmallTest, IndexReportsProgressInBytes) {
    ProgressToken progress;
    FrameIndex index;
    lammpsDumpFormat().index(*opened_.file, "traj.dump.gz", index, progress);
    EXPECT_EQ(progress.total(), opened_.file->size());
    EXPECT_EQ(progress.done(), opened_.file->size());
}

TEST_F(LammpsDumpDevSmallTest, CancelledIndexThrowsCancelled) {
    ProgressToken progress;
    progress.cancel();
    FrameIndex index;
    EXPECT_THROW(lammpsDumpFormat().index(*opened_.file, "traj.dump.gz", index, progress),
                 Cancelled);
}

// ---------------------------------------------------------------------------------------------
// OVITO's test files: each loads with checked values or is refused with a precise message.

TEST_F(LammpsDumpFormatTest, ScaledCoordinatesAreConvertedWithTheBox) {
    const Opened opened = openDump(inflate(kPeers + "animation.dump.gz"), "animation.dump.gz");
    ASSERT_EQ(opened.source->frameCount(), 11u);
    EXPECT_EQ(opened.source->timestep(10), 10000);
    const double l = 3.35919;
    const auto first = opened.frame(0);
    ASSERT_EQ(first->size(), 32u);
    EXPECT_EQ(first->ids[1], 2); // 2 1 0.25 0.25 0
    EXPECT_EQ(first->positions[1], glm::dvec3(0.25 * l, 0.25 * l, 0.0));
    const auto last = opened.frame(10);
    EXPECT_EQ(last->ids[0], 9); // 9 1 0.392566 0.340249 0.450159
    EXPECT_EQ(last->positions[0], glm::dvec3(0.392566 * l, 0.340249 * l, 0.450159 * l));
    EXPECT_FALSE(last->hasVelocities());
}

TEST_F(LammpsDumpFormatTest, PlainAndCrlfCopiesReadLikeTheGzipOne) {
    const Opened gz = openDump(inflate(kPeers + "animation.dump.gz"), "animation.dump.gz");
    const Opened plain = openDump(kPeers + "animation1.dump", "animation1.dump");
    const Opened crlf =
        openDump(kPeers + "animation.windows_encoding.dump", "animation.windows_encoding.dump");
    ASSERT_EQ(plain.source->frameCount(), 11u);
    ASSERT_EQ(crlf.source->frameCount(), 11u);
    EXPECT_FALSE(crlf.index.trailingProblem);
    for (std::size_t i = 0; i < 11; ++i) {
        const auto a = gz.frame(i), b = plain.frame(i), c = crlf.frame(i);
        EXPECT_EQ(a->ids, b->ids);
        EXPECT_EQ(a->positions, b->positions);
        EXPECT_EQ(a->ids, c->ids);
        EXPECT_EQ(a->positions, c->positions);
        EXPECT_EQ(a->box, c->box);
        EXPECT_EQ(c->timestep, std::int64_t(1000 * i));
    }
}

TEST_F(LammpsDumpFormatTest, PartialFileKeepsItsCompleteFramesAndNamesTheCutOne) {
    const Opened opened = openDump(kPeers + "animation1_partial.dump", "animation1_partial.dump");
    ASSERT_EQ(opened.source->frameCount(), 3u);
    ASSERT_TRUE(opened.index.trailingProblem);
    EXPECT_EQ(*opened.index.trailingProblem,
              "animation1_partial.dump:148: the file ends after 16 of the 32 atom lines of the "
              "frame from animation1_partial.dump:124: the incomplete frame is left out (is the "
              "file still being written?)");
    // Frame 2's last atom: 5 1 ... at line 123 is the last line of a complete frame.
    EXPECT_EQ(opened.index.indexedLines, 123u);
    EXPECT_EQ(opened.frame(2)->size(), 32u);
}

TEST_F(LammpsDumpFormatTest, CorruptedFileLeavesOutItsDamagedLastFrame) {
    const Opened opened = openDump(kPeers + "animation.corrupted.dump", "animation.corrupted.dump");
    ASSERT_EQ(opened.source->frameCount(), 9u);
    EXPECT_EQ(opened.source->timestep(8), 8000);
    ASSERT_TRUE(opened.index.trailingProblem);
    EXPECT_NE(opened.index.trailingProblem->find(
                  "animation.corrupted.dump:388: the file ends after 10 of the 32 atom lines of "
                  "the frame from animation.corrupted.dump:370"),
              std::string::npos)
        << *opened.index.trailingProblem;
    EXPECT_EQ(opened.frame(8)->size(), 32u);
}

TEST_F(LammpsDumpFormatTest, VerySmallNumberFileWithoutTypeColumnLoadsWithTypeOneAndANotice) {
    // Its last line has no line end: the frame is kept, with a warning.
    const Opened opened =
        openDump(kPeers + "very_small_fp_number.dump", "very_small_fp_number.dump");
    ASSERT_EQ(opened.source->frameCount(), 1u);
    ASSERT_TRUE(opened.index.trailingProblem);
    EXPECT_EQ(opened.index.trailingProblem->rfind(
                  "very_small_fp_number.dump:14: the file's last line has no line end", 0),
              0u);
    const auto f = opened.frame(0);
    ASSERT_EQ(f->size(), 5u);
    EXPECT_EQ(f->typeNames, (std::vector<std::string>{"1"}));
    EXPECT_EQ(f->typeName(4), "1");
    EXPECT_EQ(f->ids[4], 1605);
    ASSERT_EQ(f->notices.size(), 1u);
    EXPECT_EQ(f->notices[0].rfind("very_small_fp_number.dump:9: field 'ITEM: ATOMS'", 0), 0u)
        << f->notices[0];
    EXPECT_NE(f->notices[0].find("has no 'type' or 'element' column: every particle gets type 1"),
              std::string::npos);
}

TEST_F(LammpsDumpFormatTest, VerySmallNumbersLoadOnceTheFileHasTypes) {
    // The same file with a type column added: 6.69514e-204 (below float's range) reads as 0 in
    // the float column, while positions keep double precision and the file's order.
    std::istringstream in(readText(kPeers + "very_small_fp_number.dump"));
    std::string text;
    int lineNumber = 0;
    for (std::string line; std::getline(in, line);) {
        ++lineNumber;
        if (lineNumber == 9)
            line = "ITEM: ATOMS id type" + line.substr(std::string("ITEM: ATOMS id").size());
        else if (lineNumber > 9)
            line.insert(line.find(' '), " 1");
        text += line + "\n";
    }
    const Opened opened = openText("small.dump", text);
    const auto f = opened.frame(0);
    ASSERT_EQ(f->size(), 5u);
    EXPECT_EQ(f->ids, (std::vector<std::int64_t>{2326, 1564, 4034, 2927, 1605}));
    EXPECT_EQ(f->positions[0], glm::dvec3(-6.3494, -7.8912, -7.14365));
    EXPECT_EQ(f->box.periodicity(), (std::array<bool, 3>{false, false, false}));
    EXPECT_EQ(f->box.origin(), glm::dvec3(-20, -20, -8.00066));
    const FloatColumn* tiny = f->column("f_fixEleph[3]");
    ASSERT_NE(tiny, nullptr);
    EXPECT_EQ(tiny->values[0], 0.0f);
    EXPECT_EQ(tiny->values[1], 0.680096f);
    ASSERT_NE(f->column("radius"), nullptr);
    EXPECT_EQ(f->column("radius")->values[4], 1.25f);
}

TEST_F(LammpsDumpFormatTest, MultiSequenceFilesMapColumnsInTheirOrder) {
    const std::vector<std::pair<std::string, std::vector<std::int64_t>>> files{
        {"multi_sequence_1.dump", {0, 1000, 2000, 3000}},
        {"multi_sequence_2.dump", {4000, 5000}},
        {"multi_sequence_3.dump", {6000, 7000, 8000, 9000, 10000}}};
    for (const auto& [name, timesteps] : files) {
        SCOPED_TRACE(name);
        const Opened opened = openDump(kPeers + name, name);
        ASSERT_EQ(opened.source->frameCount(), timesteps.size());
        for (std::size_t i = 0; i < timesteps.size(); ++i) {
            EXPECT_EQ(opened.source->timestep(i), timesteps[i]);
            const auto f = opened.frame(i);
            EXPECT_EQ(f->size(), 16u);
            EXPECT_EQ(f->typeNames, (std::vector<std::string>{"1", "2"}));
        }
    }
    // "x y z type id": 1.985100031 1.684999943 0.2265000045 2 16 (frame 0, last row)
    const auto first = openDump(kPeers + "multi_sequence_1.dump", "m1").frame(0);
    EXPECT_EQ(first->ids[15], 16);
    EXPECT_EQ(first->typeName(15), "2");
    EXPECT_EQ(first->positions[15], glm::dvec3(1.985100031, 1.684999943, 0.2265000045));
    // 5.183239937 1.684999943 3.850500107 1 1 (last frame of the last file, first row)
    const auto last = openDump(kPeers + "multi_sequence_3.dump", "m3").frame(4);
    EXPECT_EQ(last->ids[0], 1);
    EXPECT_EQ(last->typeName(0), "1");
    EXPECT_EQ(last->positions[0], glm::dvec3(5.183239937, 1.684999943, 3.850500107));
}

TEST_F(LammpsDumpFormatTest, FrankReadWithoutIdOrTypeNumbersAtomsByRow) {
    // An old-style dump ("BOX BOUNDS xy xz yz", no flags) with only x y z.
    const Opened opened = openDump(inflate(kPeers + "frank_read.dump.gz"), "frank_read.dump.gz");
    ASSERT_EQ(opened.source->frameCount(), 1u);
    EXPECT_EQ(opened.source->particleCount(0), 14120u);
    const auto f = opened.frame(0);
    ASSERT_EQ(f->size(), 14120u);
    EXPECT_EQ(f->ids.front(), 1);
    EXPECT_EQ(f->ids[2], 3);
    EXPECT_EQ(f->ids.back(), 14120);
    EXPECT_EQ(f->positions[2], glm::dvec3(-1.36548, -0.708219, -25.5454));
    EXPECT_EQ(f->typeNames, (std::vector<std::string>{"1"}));
    ASSERT_EQ(f->notices.size(), 2u);
    EXPECT_EQ(f->notices[0].rfind("frank_read.dump.gz:9: field 'ITEM: ATOMS'", 0), 0u)
        << f->notices[0];
    EXPECT_NE(f->notices[0].find("numbered 1..N in row order"), std::string::npos);
    EXPECT_NE(f->notices[0].find("keeps the atoms in the same order"), std::string::npos);
}

TEST_F(LammpsDumpFormatTest, DumpWithoutIdColumnNumbersAtomsByRowInEveryLayout) {
    for (const std::string columns : {"x y z type", "type x y z", "x y z"}) {
        SCOPED_TRACE(columns);
        const bool typed = columns != "x y z";
        const auto row = [&](const std::string& xyz, const std::string& type) {
            if (!typed)
                return xyz;
            return columns.starts_with("type") ? type + " " + xyz : xyz + " " + type;
        };
        const std::string text = frame({row("1 2 3", "2"), row("4 5 6", "1")}, columns, 0) +
                                 frame({row("1.5 2 3", "2"), row("4.5 5 6", "1")}, columns, 10);
        // Two threads, split between the rows: the numbering continues across the split.
        const LammpsDumpFormat twoThreads(LammpsDumpFormat::Options{2, 1});
        const Opened opened = openDump(write("rows.dump", text), "rows.dump", twoThreads);
        ASSERT_EQ(opened.source->frameCount(), 2u);
        for (std::size_t i = 0; i < 2; ++i) {
            const auto f = opened.frame(i);
            EXPECT_EQ(f->ids, (std::vector<std::int64_t>{1, 2}));
            EXPECT_EQ(f->notices.size(), typed ? 1u : 2u);
        }
        const auto last = opened.frame(1);
        EXPECT_EQ(last->positions[1], glm::dvec3(4.5, 5, 6));
        EXPECT_EQ(last->typeName(0), typed ? "2" : "1");
    }
}

TEST_F(LammpsDumpFormatTest, DumpWithoutIdColumnWhoseAtomCountChangesIsRefusedAtThatCount) {
    const std::string text = frame({"1 1 0 0 0", "2 1 1 1 1"}, "id type x y z", 0) +
                             frame({"1 0 0 0", "1 1 1 1"}, "type x y z", 10) +
                             frame({"1 0 0 0"}, "type x y z", 20);
    try {
        openDump(write("shrinks.dump", text), "shrinks.dump");
        FAIL() << "no error";
    } catch (const Error& error) {
        EXPECT_EQ(error.context().line, 26);
        EXPECT_EQ(error.context().field, "NUMBER OF ATOMS");
        EXPECT_EQ(error.context().value, "1");
        EXPECT_NE(error.message().find("changes from 2 atoms (frame from shrinks.dump:12) to 1"),
                  std::string::npos)
            << error.message();
    }
    // With IDs the count may change.
    const std::string withIds = frame({"1 1 0 0 0", "2 1 1 1 1"}) + frame({"2 1 1 1 1"});
    EXPECT_EQ(openDump(write("ids.dump", withIds), "ids.dump").frame(1)->ids,
              (std::vector<std::int64_t>{2}));
}

TEST_F(LammpsDumpFormatTest, EllipsoidQuaternionsAndShapesBecomeFloatColumns) {
    const Opened opened = openDump(inflate(kPeers + "dump.ellipsoid.gz"), "dump.ellipsoid.gz");
    ASSERT_EQ(opened.source->frameCount(), 1u);
    const auto f = opened.frame(0);
    ASSERT_EQ(f->size(), 216u);
    EXPECT_EQ(f->box.cell(), glm::dmat3(16.2865009, 0, 0, 0, 16.2865009, 0, 0, 0, 16.2865009));
    std::vector<std::string> names;
    for (const FloatColumn& c : f->columns)
        names.push_back(c.name);
    EXPECT_EQ(names,
              (std::vector<std::string>{"OrientationX", "OrientationY", "OrientationZ",
                                        "OrientationW", "AsphericalShapeX", "AsphericalShapeY",
                                        "AsphericalShapeZ", "ColorR", "ColorG", "ColorB"}));
    // 1 12.1800003 1.17269 8.9616204 1 -0.605935 -0.208516 -0.258792 -0.722766 1.5 0.5 0.5
    // 0.0 0.5323143 1.0
    EXPECT_EQ(f->positions[0], glm::dvec3(12.1800003, 1.17269, 8.9616204));
    EXPECT_EQ(f->column("OrientationX")->values[0], -0.605935f);
    EXPECT_EQ(f->column("OrientationW")->values[0], -0.722766f);
    EXPECT_EQ(f->column("AsphericalShapeX")->values[0], 1.5f);
    EXPECT_EQ(f->column("ColorG")->values[0], 0.5323143f);
    // 216 0.257723 ... ColorB 0.0
    EXPECT_EQ(f->ids[215], 216);
    EXPECT_EQ(f->column("ColorB")->values[215], 0.0f);
}

TEST_F(LammpsDumpFormatTest, OvitoEllipsoidExportGivesEachParticleItsSemiAxesAndOrientation) {
    // OVITO's own export names (AsphericalShapeX/Y/Z: semi-axes, OrientationX/Y/Z/W).
    const Opened opened = openDump(inflate(kPeers + "dump.ellipsoid.gz"), "dump.ellipsoid.gz");
    const auto f = opened.frame(0);
    const ParticleShapes shapes(*f);
    ASSERT_TRUE(shapes.hasEllipsoids());
    EXPECT_FALSE(shapes.hasRadii());
    EXPECT_TRUE(shapes.isEllipsoid(0));
    EXPECT_EQ(shapes.semiAxes(0), glm::vec3(1.5f, 0.5f, 0.5f));
    // 1 12.18 1.17269 8.96162 1 -0.605935 -0.208516 -0.258792 -0.722766 ...: (x, y, z, w).
    const glm::quat q = shapes.orientation(0);
    const glm::quat written(-0.722766f, -0.605935f, -0.208516f, -0.258792f);
    EXPECT_NEAR(std::abs(glm::dot(q, glm::normalize(written))), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::length(q), 1.0f, 1e-6f);
}

TEST_F(LammpsDumpFormatTest, LammpsShapeColumnsAreDiametersAndZeroShapeStaysASphere) {
    const Opened opened = openDump(kData + "/samples/ellipsoids.lammpstrj", "ellipsoids");
    const auto f = opened.frame(0);
    const ParticleShapes shapes(*f);
    ASSERT_TRUE(shapes.hasEllipsoids());
    EXPECT_EQ(shapes.semiAxes(1), glm::vec3(1.5f, 0.5f, 0.5f));
    // quatw 0.7071068, quatk 0.7071068: a quarter turn about z takes the long body x axis to y.
    const glm::vec3 longAxis = shapes.orientation(1) * glm::vec3(1, 0, 0);
    EXPECT_NEAR(longAxis.x, 0.0f, 1e-6f);
    EXPECT_NEAR(longAxis.y, 1.0f, 1e-6f);
    EXPECT_TRUE(shapes.isEllipsoid(0));
    EXPECT_FALSE(shapes.isEllipsoid(2));
}

TEST_F(LammpsDumpFormatTest, RadiusOrDiameterColumnGivesEachParticleItsRadius) {
    const auto granular = openDump(kData + "/samples/granular.dump", "granular").frame(0);
    const ParticleShapes diameters(*granular);
    ASSERT_TRUE(diameters.hasRadii());
    EXPECT_EQ(diameters.radius(0), 0.5f);
    EXPECT_EQ(diameters.radius(1), 1.0f);
    EXPECT_EQ(diameters.radius(2), 0.25f);
    EXPECT_FALSE(diameters.hasEllipsoids());
    const auto radii = openText("r.dump", frame({"1 1 0 0 0 0.75"}, "id type x y z radius"));
    EXPECT_EQ(ParticleShapes(*radii.frame(0)).radius(0), 0.75f);
    EXPECT_FALSE(ParticleShapes(*openText("plain.dump", frame(kThreeRows)).frame(0)).hasRadii());
}

// ---------------------------------------------------------------------------------------------
// Boxes.

TEST_F(LammpsDumpFormatTest, TriclinicBoundingBoxBecomesOriginAndCellVectors) {
    // xlo 1, xhi 11, ylo -2, yhi 6, zlo 0, zhi 5, xy 3, xz -1, yz 2, written as LAMMPS does:
    // xlo_bound = 1 + min(0, 3, -1, 2) = 0, xhi_bound = 11 + max(0, 3, -1, 2) = 14,
    // ylo_bound = -2 + min(0, 2) = -2, yhi_bound = 6 + max(0, 2) = 8.
    const std::string text =
        frame({"1 1 0.5 0.5 0.5", "2 1 0 0 0", "3 1 1 0 0"}, "id type xs ys zs", 0, "",
              "xy xz yz pp fs ff\n0 14 3\n-2 8 -1\n0 5 2");
    const auto f = openText("tri.dump", text).frame(0);
    EXPECT_EQ(f->box.origin(), glm::dvec3(1, -2, 0));
    EXPECT_EQ(f->box.cellVector(0), glm::dvec3(10, 0, 0));
    EXPECT_EQ(f->box.cellVector(1), glm::dvec3(3, 8, 0));
    EXPECT_EQ(f->box.cellVector(2), glm::dvec3(-1, 2, 5));
    EXPECT_EQ(f->box.periodicity(), (std::array<bool, 3>{true, false, false}));
    // Scaled coordinates are fractions of the tilted cell.
    EXPECT_EQ(f->positions[0], glm::dvec3(7, 3, 2.5));
    EXPECT_EQ(f->positions[1], glm::dvec3(1, -2, 0));
    EXPECT_EQ(f->positions[2], glm::dvec3(11, -2, 0));
}

TEST_F(LammpsDumpFormatTest, OnlyPpBoundariesArePeriodic) {
    const std::vector<std::pair<std::string, std::array<bool, 3>>> cases{
        {"pp pp pp", {true, true, true}},
        {"ff ss mm", {false, false, false}},
        {"pp pf fp", {true, false, false}},
        {"fs pp sm", {false, true, false}},
        {"mm ff pp", {false, false, true}}};
    for (const auto& [flags, periodic] : cases) {
        SCOPED_TRACE(flags);
        const auto f = openText("b.dump", frame(kThreeRows, "id type x y z", 0, "",
                                                flags + "\n-1 2\n-3 4\n-5 6"))
                           .frame(0);
        EXPECT_EQ(f->box.periodicity(), periodic);
        EXPECT_EQ(f->box.origin(), glm::dvec3(-1, -3, -5));
        EXPECT_EQ(f->box.cell(), glm::dmat3(3, 0, 0, 0, 7, 0, 0, 0, 11));
    }
}

// ---------------------------------------------------------------------------------------------
// Columns, types, coordinates.

TEST_F(LammpsDumpFormatTest, ColumnsAreMappedByTheHeaderInAnyOrder) {
    const std::string text =
        frame({"0.5 -1 2 1.0 2.0 3.0 7 1 0.1 0.2 0.3 1 0 -1", "-0.25 3 1 4.0 5.0 6.0 9 2 0.4 0.5 "
                                                              "0.6 0 2 0"},
              "q c_pe[1] mol x y z id type vx vy vz ix iy iz");
    const auto f = openText("cols.dump", text).frame(0);
    ASSERT_EQ(f->size(), 2u);
    EXPECT_EQ(f->ids, (std::vector<std::int64_t>{7, 9}));
    EXPECT_EQ(f->moleculeIds, (std::vector<std::int64_t>{2, 1}));
    EXPECT_EQ(f->positions[1], glm::dvec3(4, 5, 6));
    EXPECT_EQ(f->velocities[0], glm::dvec3(0.1, 0.2, 0.3));
    EXPECT_EQ(f->imageFlags[0], glm::ivec3(1, 0, -1));
    EXPECT_EQ(f->imageFlags[1], glm::ivec3(0, 2, 0));
    ASSERT_EQ(f->columns.size(), 2u);
    EXPECT_EQ(f->columns[0].name, "q");
    EXPECT_EQ(f->columns[0].values, (std::vector<float>{0.5f, -0.25f}));
    EXPECT_EQ(f->columns[1].name, "c_pe[1]");
    EXPECT_EQ(f->columns[1].values, (std::vector<float>{-1.0f, 3.0f}));
    EXPECT_EQ(f->typeNames, (std::vector<std::string>{"1", "2"}));
}

TEST_F(LammpsDumpFormatTest, NumericTypesAreSortedNumerically) {
    const auto f =
        openText("t.dump",
                 frame({"1 10 0 0 0", "2 2 0 0 0", "3 1 0 0 0", "4 10 0 0 0", "5 300 0 0 0"}))
            .frame(0);
    EXPECT_EQ(f->typeNames, (std::vector<std::string>{"1", "2", "10", "300"}));
    EXPECT_EQ(f->typeIndices, (std::vector<std::uint32_t>{2, 1, 0, 2, 3}));
}

TEST_F(LammpsDumpFormatTest, ElementNamesAreTheTypesWhenWritten) {
    const auto f = openText("e.dump", frame({"1 2 Kr 0 0 0", "2 1 Ar 0 0 0", "3 2 Kr 0 0 0"},
                                            "id type element x y z"))
                       .frame(0);
    EXPECT_EQ(f->typeNames, (std::vector<std::string>{"Ar", "Kr"}));
    EXPECT_EQ(f->typeIndices, (std::vector<std::uint32_t>{1, 0, 1}));
    EXPECT_TRUE(f->columns.empty());
}

TEST_F(LammpsDumpFormatTest, TypeLabelsAreNamesAfterTheNumbers) {
    const auto f =
        openText("l.dump", frame({"1 C 0 0 0", "2 2 0 0 0", "3 Ar 0 0 0", "4 C 0 0 0"})).frame(0);
    EXPECT_EQ(f->typeNames, (std::vector<std::string>{"2", "Ar", "C"}));
    EXPECT_EQ(f->typeIndices, (std::vector<std::uint32_t>{2, 0, 1, 2}));
}

TEST_F(LammpsDumpFormatTest, ManyDistinctTypeNamesAreSortedAndIndexed) {
    // One element name per atom, in descending order: each must land on its sorted index.
    const int atoms = 50000;
    const auto name = [&](int i) {
        return std::string("E").append(std::to_string(100000 + atoms - 1 - i));
    };
    std::vector<std::string> rows;
    for (int i = 0; i < atoms; ++i)
        rows.push_back(std::to_string(i + 1) + " " + name(i) + " 0 0 0");
    const auto f = openText("many.dump", frame(rows, "id element x y z")).frame(0);
    ASSERT_EQ(f->typeNames.size(), std::size_t(atoms));
    EXPECT_TRUE(std::is_sorted(f->typeNames.begin(), f->typeNames.end()));
    for (int i = 0; i < atoms; i += 997)
        EXPECT_EQ(f->typeName(std::size_t(i)), name(i));
}

TEST_F(LammpsDumpFormatTest, WrappedCoordinatesArePreferredAndTheOthersKept) {
    const auto f =
        openText("w.dump", frame({"1 1 12.5 1 1 2.5 1 1"}, "id type xu yu zu x y z")).frame(0);
    EXPECT_EQ(f->positions[0], glm::dvec3(2.5, 1, 1));
    ASSERT_NE(f->column("xu"), nullptr);
    EXPECT_EQ(f->column("xu")->values[0], 12.5f);
}

TEST_F(LammpsDumpFormatTest, UnwrappedCoordinatesAreStoredAsWritten) {
    const auto f =
        openText("u.dump", frame({"1 1 -13.25 4 27", "2 1 1 2 3"}, "id type xu yu zu")).frame(0);
    EXPECT_EQ(f->positions[0], glm::dvec3(-13.25, 4, 27));
    EXPECT_TRUE(f->columns.empty());
}

TEST_F(LammpsDumpFormatTest, ScaledUnwrappedCoordinatesAreConvertedWithTheBox) {
    const auto f = openText("su.dump", frame({"1 1 1.5 -0.5 0.25"}, "id type xsu ysu zsu", 0, "",
                                             "pp pp pp\n2 4\n0 10\n-1 1"))
                       .frame(0);
    EXPECT_EQ(f->positions[0], glm::dvec3(5, -5, -0.5));
}

TEST_F(LammpsDumpFormatTest, AtomCountsMayChangeAndIdsKeepTheFileOrder) {
    const std::string text =
        frame({"5 1 0 0 0", "3 1 1 1 1", "9 1 2 2 2"}, "id type x y z", 10) +
        frame({"9 1 0 0 0", "5 1 1 1 1"}, "id type x y z", 20) +
        frame({"1 1 3 3 3", "7 1 1 1 1", "2 1 0 0 0", "8 1 0 0 0"}, "id type x y z", 30);
    const Opened opened = openText("n.dump", text);
    ASSERT_EQ(opened.source->frameCount(), 3u);
    EXPECT_EQ(opened.source->particleCount(1), 2u);
    EXPECT_EQ(opened.frame(0)->ids, (std::vector<std::int64_t>{5, 3, 9}));
    EXPECT_EQ(opened.frame(1)->ids, (std::vector<std::int64_t>{9, 5}));
    EXPECT_EQ(opened.frame(2)->ids, (std::vector<std::int64_t>{1, 7, 2, 8}));
    EXPECT_EQ(opened.frame(2)->positions[0], glm::dvec3(3, 3, 3));
    EXPECT_EQ(opened.frame(2)->timestep, 30);
}

TEST_F(LammpsDumpFormatTest, UnitsTimeAndOldFlaglessBoxesAreRead) {
    std::string text = "ITEM: UNITS\nlj\nITEM: TIME\n0.5\n" +
                       frame(kThreeRows, "id type x y z", 100, "", "\n0 10\n0 10\n0 10");
    text += "ITEM: TIME\n1.0\n" + frame(kThreeRows, "id type x y z", 200);
    const Opened opened = openText("ut.dump", text);
    ASSERT_EQ(opened.source->frameCount(), 2u);
    EXPECT_EQ(opened.index.frames[1].firstLine, 17u);
    const auto first = opened.frame(0);
    EXPECT_EQ(first->timestep, 100);
    EXPECT_EQ(first->box.periodicity(), (std::array<bool, 3>{true, true, true}));
    EXPECT_EQ(opened.frame(1)->timestep, 200);
}

TEST_F(LammpsDumpFormatTest, TrailingBlankLinesAreNotAProblem) {
    const Opened opened = openText("blank.dump", frame(kThreeRows) + "\n  \n\n");
    ASSERT_EQ(opened.source->frameCount(), 1u);
    EXPECT_FALSE(opened.index.trailingProblem);
    EXPECT_EQ(opened.frame(0)->size(), 3u);
}

TEST_F(LammpsDumpFormatTest, ALastLineWithoutLineEndIsKeptAndReadAgainWhenTheFileGrows) {
    // Other tools end files so; but a writer may also have stopped in the middle of
    // "3 2 7.5 8.5 9.5123". The frame is kept with a warning, and read again by the next scan.
    std::string second = frame({"1 1 0 0 0", "2 1 0 0 0", "3 1 0 0 9.5"}, "id type x y z", 5);
    second.pop_back();
    const fs::path path = write("open.dump", frame(kThreeRows) + second);
    RandomAccessFile file(path.string());
    ProgressToken progress;
    FrameIndex index;
    lammpsDumpFormat().index(file, "open.dump", index, progress);
    ASSERT_EQ(index.frames.size(), 2u);
    ASSERT_TRUE(index.trailingProblem);
    EXPECT_EQ(index.trailingProblem->rfind("open.dump:24: the file's last line has no line end", 0),
              0u)
        << *index.trailingProblem;
    EXPECT_EQ(index.indexedBytes, file.size());

    append(path, "123\n" + frame(kThreeRows, "id type x y z", 7));
    lammpsDumpFormat().index(file, "open.dump", index, progress);
    ASSERT_EQ(index.frames.size(), 3u);
    EXPECT_FALSE(index.trailingProblem);
    const IndexedFrameSource source(std::make_shared<RandomAccessFile>(path.string()), "open.dump",
                                    index, lammpsDumpFormat());
    EXPECT_EQ(source.readFrame(1)->positions[2], glm::dvec3(0, 0, 9.5123));
    EXPECT_EQ(source.readFrame(2)->timestep, 7);
}

TEST_F(LammpsDumpFormatTest, AFileCutInAnEarlierAtomLineLeavesThatFrameOut) {
    std::string text = frame(kThreeRows) + frame(kThreeRows, "id type x y z", 10);
    text.resize(text.size() - 26); // "2 1 4." of the second frame's second row is left
    const Opened cut = openText("cut2.dump", text);
    ASSERT_EQ(cut.source->frameCount(), 1u);
    ASSERT_TRUE(cut.index.trailingProblem);
    EXPECT_NE(cut.index.trailingProblem->find(
                  "cut2.dump:23: the file ends in the middle of atom line 2 of the 3 atom lines "
                  "of the frame from cut2.dump:13"),
              std::string::npos)
        << *cut.index.trailingProblem;
}

TEST_F(LammpsDumpFormatTest, AHeaderCutByTheEndOfTheFileIsLeftOutWithAWarning) {
    const Opened opened =
        openText("head.dump", frame(kThreeRows) + "ITEM: TIMESTEP\n1000\nITEM: NUMBER OF ATOMS\n");
    ASSERT_EQ(opened.source->frameCount(), 1u);
    ASSERT_TRUE(opened.index.trailingProblem);
    EXPECT_NE(opened.index.trailingProblem->find(
                  "head.dump:16: the file ends in a frame header, where the NUMBER OF ATOMS "
                  "value was expected"),
              std::string::npos)
        << *opened.index.trailingProblem;
    const Opened cut = openText("item.dump", frame(kThreeRows) + "ITEM: TIMES");
    ASSERT_EQ(cut.source->frameCount(), 1u);
    ASSERT_TRUE(cut.index.trailingProblem);
    EXPECT_NE(cut.index.trailingProblem->find("item.dump:13: the file ends in the middle"),
              std::string::npos);
}

TEST_F(LammpsDumpFormatTest, AGrownFileIsIndexedFromWhereTheLastScanEnded) {
    const std::string whole = frame(kThreeRows, "id type x y z", 0) +
                              frame(kThreeRows, "id type x y z", 10) +
                              frame({"1 1 0 0 0", "2 1 0 0 0", "3 1 0 0 x"}, "id type x y z", 20);
    const std::size_t cut = whole.size() - 20;
    const fs::path path = write("grow.dump", whole.substr(0, cut));
    RandomAccessFile file(path.string());
    ProgressToken progress;
    FrameIndex index;
    lammpsDumpFormat().index(file, "grow.dump", index, progress);
    ASSERT_EQ(index.frames.size(), 2u);
    EXPECT_TRUE(index.trailingProblem);
    EXPECT_EQ(index.indexedLines, 24u);

    append(path, whole.substr(cut));
    lammpsDumpFormat().index(file, "grow.dump", index, progress);
    ASSERT_EQ(index.frames.size(), 3u);
    EXPECT_FALSE(index.trailingProblem);
    EXPECT_EQ(progress.done(), whole.size());
    FrameIndex fresh;
    lammpsDumpFormat().index(file, "grow.dump", fresh, progress);
    ASSERT_EQ(fresh.frames.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(index.frames[i].offset, fresh.frames[i].offset);
        EXPECT_EQ(index.frames[i].length, fresh.frames[i].length);
        EXPECT_EQ(index.frames[i].firstLine, fresh.frames[i].firstLine);
        EXPECT_EQ(index.frames[i].timestep, fresh.frames[i].timestep);
    }
    EXPECT_EQ(index.indexedBytes, fresh.indexedBytes);
    EXPECT_EQ(index.indexedLines, fresh.indexedLines);
    // Line numbers continue across the resumed scan: the bad value is on line 36.
    const IndexedFrameSource source(std::make_shared<RandomAccessFile>(path.string()), "grow.dump",
                                    index, lammpsDumpFormat());
    try {
        source.readFrame(2);
        FAIL() << "no error";
    } catch (const Error& error) {
        EXPECT_STREQ(error.what(), "grow.dump:36: field 'z': is not a number (value 'x')");
    }
}

TEST_F(LammpsDumpFormatTest, ASplitFrameParsesAndFailsExactlyLikeOneThread) {
    // Rows of every kind of column, IDs shuffled, in a frame split into 4 runs of lines.
    std::vector<std::string> rows;
    for (int i = 0; i < 3000; ++i) {
        const int id = (i * 7919) % 3000 + 1;
        const int type = std::vector<int>{3, 1, 12, 2}[i % 4];
        rows.push_back(std::to_string(id) + " " + std::to_string(type) + " " +
                       std::to_string(i * 0.001) + " " + std::to_string(-i * 0.5) + " 1e-3 " +
                       std::to_string(i % 5 - 2) + " 0 1 " + std::to_string(i * 0.25) + " " +
                       std::to_string(i / 10));
    }
    const std::string columns = "id type x y z ix iy iz c_pe mol";
    LammpsDumpFormat::Options split;
    split.threads = 4;
    split.minBytesPerThread = 1;
    const LammpsDumpFormat one, four(split);
    const auto a = openText("s1.dump", frame(rows, columns), one).frame(0);
    const auto b = openText("s4.dump", frame(rows, columns), four).frame(0);
    EXPECT_EQ(a->ids, b->ids);
    EXPECT_EQ(a->positions, b->positions);
    EXPECT_EQ(a->imageFlags, b->imageFlags);
    EXPECT_EQ(a->moleculeIds, b->moleculeIds);
    EXPECT_EQ(a->typeNames, (std::vector<std::string>{"1", "2", "3", "12"}));
    EXPECT_EQ(a->typeNames, b->typeNames);
    EXPECT_EQ(a->typeIndices, b->typeIndices);
    ASSERT_EQ(b->columns.size(), 1u);
    EXPECT_EQ(a->columns[0].values, b->columns[0].values);
    EXPECT_EQ(b->ids[2999], (2999 * 7919) % 3000 + 1);

    // Errors in the first and in a later run, and a duplicate ID across runs: the same message
    // (and line) as with one thread.
    const std::vector<std::pair<std::size_t, std::string>> damage{
        {10, "11 1 0 0 nan 0 0 0 0 0"},
        {2500, "2501 1 0 0 0 0 0 0 0.5.5 0"},
        {2999, (rows[3].substr(0, rows[3].find(' '))) + " 1 0 0 0 0 0 0 0 0"}};
    for (const auto& [at, row] : damage) {
        SCOPED_TRACE(row);
        std::vector<std::string> bad = rows;
        bad[at] = row;
        std::string oneMessage, fourMessage;
        try {
            openText("e1.dump", frame(bad, columns), one).frame(0);
        } catch (const Error& error) {
            oneMessage = error.what();
        }
        try {
            openText("e1.dump", frame(bad, columns), four).frame(0);
        } catch (const Error& error) {
            fourMessage = error.what();
        }
        EXPECT_NE(oneMessage.find("e1.dump:" + std::to_string(10 + at) + ": "), std::string::npos)
            << oneMessage;
        EXPECT_EQ(oneMessage, fourMessage);
    }
}

TEST_F(LammpsDumpFormatTest, NumbersReadBitForBitAsFromCharsReadsThem) {
    // The reader takes a fast path for short decimals; it must give exactly what
    // std::from_chars gives, for every way numbers are written.
    std::vector<std::string> tokens{"0",
                                    "-0",
                                    "-0.000",
                                    "9007199254740992",
                                    "9007199254740993",
                                    "9007199254740993.0",
                                    "1e22",
                                    "1e23",
                                    "1e-22",
                                    "1e-23",
                                    "123456789012345678",
                                    "12345678901234567890",
                                    "0.1",
                                    "0.30000000000000004",
                                    "4.9406564584124654e-324",
                                    "2.2250738585072014e-308",
                                    "1.7976931348623157e308",
                                    ".5",
                                    "5.",
                                    "-.25e+3",
                                    "00000000000000000000001",
                                    "1E5",
                                    "1e+05",
                                    "-1.5E-3",
                                    "7e0",
                                    "0.000000000000000000000000000001"};
    std::mt19937_64 random(42);
    std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
    std::uniform_int_distribution<int> scale(-30, 30);
    const std::vector<const char*> formats{"%g", "%.5f", "%.8g", "%.16e", "%.17g", "%.3e", "%.0f"};
    char buffer[64];
    while (tokens.size() < 60000) {
        const double value = mantissa(random) * std::pow(10.0, scale(random));
        std::snprintf(buffer, sizeof buffer, formats[tokens.size() % formats.size()], value);
        tokens.push_back(buffer);
    }
    std::vector<std::string> rows;
    for (std::size_t i = 0; i + 6 <= tokens.size(); i += 6)
        rows.push_back(std::to_string(i + 1) + " 1 " + tokens[i] + " " + tokens[i + 1] + " " +
                       tokens[i + 2] + " " + tokens[i + 3] + " " + tokens[i + 4] + " " +
                       tokens[i + 5]);
    const auto f = openText("numbers.dump", frame(rows, "id type x y z vx vy vz")).frame(0);
    ASSERT_EQ(f->size(), rows.size());
    for (std::size_t i = 0; i < tokens.size(); ++i) {
        double expected = 0.0;
        const std::string& token = tokens[i];
        ASSERT_EQ(std::from_chars(token.data(), token.data() + token.size(), expected).ec,
                  std::errc())
            << token;
        const glm::dvec3& v = i % 6 < 3 ? f->positions[i / 6] : f->velocities[i / 6];
        const double got = v[int(i % 3)];
        EXPECT_EQ(std::memcmp(&got, &expected, sizeof got), 0)
            << token << " read as " << got << ", from_chars gives " << expected;
    }
}

TEST_F(LammpsDumpFormatTest, RecognisesDumpsByContentOrName) {
    const LammpsDumpFormat& format = lammpsDumpFormat();
    EXPECT_TRUE(format.recognises("run.txt", "ITEM: TIMESTEP\n0\n"));
    EXPECT_TRUE(format.recognises("run.txt", "ITEM: UNITS\nlj\n"));
    EXPECT_TRUE(format.recognises("/data/traj.lammpstrj", ""));
    EXPECT_TRUE(format.recognises("/data/dump.ellipsoid", "garbage"));
    EXPECT_FALSE(format.recognises("run.xyz", "3\ncomment\nAr 0 0 0\n"));
    EXPECT_EQ(formatByKey("lammps-dump"), &format);
    EXPECT_EQ(&detectFormat("run.txt", "run.txt", "ITEM: TIMESTEP\n0\n"), &format);
}

// ---------------------------------------------------------------------------------------------
// Bad input: each gives an Error naming file, line (or byte) and field.

struct BadInput {
    std::string what;
    std::string text;
    bool failsInIndex; // else reading frame `frame` fails
    std::size_t frame;
    std::int64_t line; // -1: a byte offset instead
    std::string field;
    std::string message; // part of the message
    std::string value = {};
};

const std::string kGood = frame(kThreeRows, "id type x y z", 99);

std::vector<BadInput> badInputs() {
    std::string garbage;
    for (int i = 0; i < 3000; ++i)
        garbage += static_cast<char>((i * 37 + 11) % 256);
    return {
        {"empty file", "", true, 0, -1, "", "is empty"},
        {"binary garbage", garbage, true, 0, 1, "", "is not a LAMMPS text dump"},
        {"malformed number", frame({"1 1 1 2 3", "2 1 4 5.0.1 6", "3 1 7 8 9"}) + kGood, false, 0,
         11, "y", "is not a number", "5.0.1"},
        {"malformed id", frame({"1 1 1 2 3", "x2 1 4 5 6", "3 1 7 8 9"}), false, 0, 11, "id",
         "is not an integer", "x2"},
        {"negative radius", frame({"1 1 0 0 0 0.5", "2 1 0 0 0 -0.5"}, "id type x y z radius"),
         false, 0, 11, "radius", "is not a size (a finite number >= 0)", "-0.5"},
        {"NaN diameter", frame({"1 1 0 0 0 nan"}, "id type x y z diameter"), false, 0, 10,
         "diameter", "is not a size"},
        {"negative ellipsoid shape",
         frame({"1 1 0 0 0 1 -1 1 1 0 0 0"},
               "id type x y z shapex shapey shapez quatw quati quatj quatk"),
         false, 0, 10, "shapey", "is not a size"},
        {"zero quaternion of an ellipsoid",
         frame({"1 1 0 0 0 0 0 0 0 0 0 0", "2 1 0 0 0 3 1 1 0 0 0 0"},
               "id type x y z shapex shapey shapez quatw quati quatj quatk"),
         false, 0, 11, "quatw", "the orientation quaternion of this ellipsoid has zero length"},
        {"incomplete coordinates", frame({"1 1 0 0 0 0"}, "id type x y xs ys"), false, 0, 9,
         "ITEM: ATOMS", "has no complete coordinate triple"},
        {"non-numeric extra column", frame({"1 1 0 0 0 0.5", "2 1 0 0 0 abc"}, "id type x y z q"),
         false, 0, 11, "q", "is not a number", "abc"},
        {"NaN coordinate", frame({"1 1 0 0 nan"}), false, 0, 10, "z", "is not finite", "nan"},
        {"infinite velocity", frame({"1 1 0 0 0 0 -inf 0"}, "id type x y z vx vy vz"), false, 0, 10,
         "vy", "is not finite", "-inf"},
        {"fewer rows than NUMBER OF ATOMS", frame(kThreeRows, "id type x y z", 0, "4") + kGood,
         false, 0, 13, "NUMBER OF ATOMS",
         "NUMBER OF ATOMS is 4 but the frame has only 3 atom lines (from bad.dump:10)"},
        {"more rows than NUMBER OF ATOMS", frame(kThreeRows, "id type x y z", 0, "2") + kGood,
         false, 0, 12, "NUMBER OF ATOMS",
         "the frame has more atom lines than NUMBER OF ATOMS (2, bad.dump:4)", "3"},
        {"absurd NUMBER OF ATOMS", frame(kThreeRows, "id type x y z", 0, "1000000000000") + kGood,
         false, 0, 13, "NUMBER OF ATOMS",
         "NUMBER OF ATOMS is 1000000000000 but the frame has only 3"},
        {"duplicate id", frame({"1 1 0 0 0", "2 1 0 0 0", "1 1 0 0 0"}), false, 0, 12, "id",
         "appears twice in one frame (first at bad.dump:10)", "1"},
        {"sparse duplicate id",
         frame({"100000000000 1 0 0 0", "2 1 0 0 0", "100000000000 1 0 0 0"}), false, 0, 12, "id",
         "appears twice", "100000000000"},
        {"missing value", frame({"1 1 0 0 0", "2 1 4 5", "3 1 7 8 9"}), false, 0, 11, "z",
         "is missing"},
        {"extra value", frame({"1 1 0 0 0", "2 1 4 5 6 7", "3 1 7 8 9"}), false, 0, 11, "",
         "has more values than the 5 columns", "7"},
        {"blank atom line",
         frame({"1 1 0 0 0", "", "2 1 0 0 0", "3 1 0 0 0"}, "id type x y z", 0, "3") + kGood, false,
         0, 11, "", "is blank where atom line 2 of 3 was expected"},
        {"image flag not an integer", frame({"1 1 0 0 0 1.5 0 0"}, "id type x y z ix iy iz"), false,
         0, 10, "ix", "is not an image flag", "1.5"},
        {"type starting with a digit", frame({"1 1a 0 0 0"}), false, 0, 10, "type",
         "is not an integer", "1a"},
        {"column named twice", frame({"1 1 0 0 0 0"}, "id type x y z x"), false, 0, 9,
         "ITEM: ATOMS", "names column 'x' twice"},
        {"malformed NUMBER OF ATOMS", kGood + frame(kThreeRows, "id type x y z", 0, "3x"), true, 0,
         16, "NUMBER OF ATOMS", "is not a non-negative integer", "3x"},
        {"negative NUMBER OF ATOMS", frame(kThreeRows, "id type x y z", 0, "-3"), true, 0, 4,
         "NUMBER OF ATOMS", "is not a non-negative integer", "-3"},
        {"malformed TIMESTEP", "ITEM: TIMESTEP\n1e\n", true, 0, 2, "TIMESTEP", "is not an integer",
         "1e"},
        {"bad boundary flag", frame(kThreeRows, "id type x y z", 0, "", "pp px pp\n0 1\n0 1\n0 1"),
         true, 0, 5, "BOX BOUNDS", "is not a boundary flag pair", "px"},
        {"general triclinic box",
         frame(kThreeRows, "id type x y z", 0, "",
               "abc origin pp pp pp\n1 0 0 0\n0 1 0 0\n0 0 1 0"),
         true, 0, 5, "BOX BOUNDS", "'abc origin' boxes are not supported"},
        {"bad box value", frame(kThreeRows, "id type x y z", 0, "", "pp pp pp\n0 1\n0 ten\n0 1"),
         true, 0, 7, "BOX BOUNDS", "is not a number", "ten"},
        {"inverted box", frame(kThreeRows, "id type x y z", 0, "", "pp pp pp\n0 1\n0 1\n5 1"), true,
         0, 8, "BOX BOUNDS", "upper bound below its lower bound"},
        {"tilt without xy xz yz",
         frame(kThreeRows, "id type x y z", 0, "", "pp pp pp\n0 1 0.5\n0 1\n0 1"), true, 0, 6,
         "BOX BOUNDS", "a tilt factor needs 'BOX BOUNDS xy xz yz'"},
        {"unknown item", kGood + "ITEM: ENTRIES c_1\n", true, 0, 13, "ITEM",
         "is not an item of a LAMMPS particle dump", "ENTRIES c_1"},
        {"header without TIMESTEP",
         "ITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 "
         "1\n0 1\nITEM: ATOMS id type x y z\n1 1 0 0 0\n",
         true, 0, 7, "ITEM: ATOMS", "frame header has no ITEM: TIMESTEP"},
        {"item twice in a header", "ITEM: TIMESTEP\n0\nITEM: TIMESTEP\n", true, 0, 3, "TIMESTEP",
         "appears twice in one frame header"},
        // A line that is no item after a frame's atom lines is one atom line too many.
        {"garbage between frames", kGood + "hello\n" + kGood, false, 0, 13, "NUMBER OF ATOMS",
         "the frame has more atom lines than NUMBER OF ATOMS (3, bad.dump:4)", "hello"},
    };
}

TEST_F(LammpsDumpFormatTest, BadInputGivesAnErrorNamingFileLineAndField) {
    for (const BadInput& bad : badInputs()) {
        SCOPED_TRACE(bad.what);
        const fs::path path = write("bad.dump", bad.text);
        try {
            const Opened opened = openDump(path, "bad.dump");
            ASSERT_FALSE(bad.failsInIndex) << "index() accepted it";
            ASSERT_GT(opened.source->frameCount(), bad.frame);
            opened.frame(bad.frame);
            ADD_FAILURE() << "no error";
            continue;
        } catch (const Error& error) {
            EXPECT_EQ(error.context().file, "bad.dump");
            if (bad.line >= 0) {
                EXPECT_EQ(error.context().line, bad.line) << error.what();
            } else {
                EXPECT_EQ(error.context().byteOffset, 0) << error.what();
            }
            EXPECT_EQ(error.context().field, bad.field) << error.what();
            EXPECT_NE(error.message().find(bad.message), std::string::npos) << error.what();
            if (!bad.value.empty()) {
                EXPECT_EQ(error.context().value, bad.value) << error.what();
            }
        }
    }
}

TEST_F(LammpsDumpFormatTest, AFrameWithAWrongCountLeavesTheOtherFramesReadable) {
    const Opened opened =
        openText("mixed.dump", kGood + frame(kThreeRows, "id type x y z", 5, "7") + kGood);
    ASSERT_EQ(opened.source->frameCount(), 3u);
    EXPECT_EQ(opened.frame(0)->size(), 3u);
    EXPECT_THROW(opened.frame(1), Error);
    EXPECT_EQ(opened.frame(2)->size(), 3u);
    EXPECT_EQ(opened.index.frames[2].firstLine, 25u);
}

} // namespace
} // namespace coalesce::model::io
