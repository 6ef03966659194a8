#include "model/io/ExtendedXyzFormat.h"

#include "FormatTestSupport.h"
#include "model/io/FormatRegistry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace coalesce::model;
using namespace coalesce::model::io;
using namespace coalesce::model::io::test;
using ::testing::HasSubstr;

namespace {

const TrajectoryFormat& xyz() {
    return extendedXyzFormat();
}

std::shared_ptr<const ParticleFrame> onlyFrame(const std::string& path) {
    const Indexed file = indexWith(xyz(), path);
    EXPECT_EQ(file.source->frameCount(), 1u);
    return file.source->readFrame(0);
}

} // namespace

// The extended XYZ sample from OVITO's tests: Lattice, Time and a Properties list with
// R, I, L and S columns.
TEST(ExtendedXyzFormat, SiHSampleLoadsBoxTypesAndEveryColumnKind) {
    const auto frame = onlyFrame(testData("peer-samples/xyz/SiH.extended.xyz"));
    ASSERT_EQ(frame->size(), 101u);
    EXPECT_EQ(frame->box, Box::orthogonal({0, 0, 0}, {22, 22, 22}, {true, true, true}));
    // Time=3.2 is not a whole number, so the timestep is the frame number.
    EXPECT_EQ(frame->timestep, 0);
    EXPECT_EQ(frame->typeName(0), "Si");
    EXPECT_EQ(frame->typeName(100), "H");
    EXPECT_EQ(frame->positions[0], glm::dvec3(1.43615142, 1.34829244, 1.34829310));
    EXPECT_EQ(frame->positions[100], glm::dvec3(0.90186976, 6.34667902, 6.25979332));
    EXPECT_EQ(frame->ids.front(), 1);
    EXPECT_EQ(frame->ids.back(), 101);
    EXPECT_FALSE(frame->hasVelocities());

    std::vector<std::string> names;
    for (const FloatColumn& column : frame->columns)
        names.push_back(column.name);
    // "s" is a string column: not kept.
    EXPECT_EQ(names,
              (std::vector<std::string>{"Z", "map_shift.0", "map_shift.1", "map_shift.2",
                                        "n_neighb", "force.0", "force.1", "force.2", "log"}));
    EXPECT_EQ(frame->column("Z")->values[0], 14.0f);
    EXPECT_EQ(frame->column("Z")->values[100], 1.0f);
    EXPECT_EQ(frame->column("map_shift.0")->values[2], -3.0f);
    EXPECT_EQ(frame->column("map_shift.2")->values[100], -6.0f);
    EXPECT_EQ(frame->column("log")->values[0], 1.0f); // T
    EXPECT_EQ(frame->column("log")->values[4], 0.0f); // F
    EXPECT_EQ(frame->column("log")->values[100], 1.0f);
}

TEST(ExtendedXyzFormat, LiHSampleHasTwoFramesOfDifferentSize) {
    const Indexed file = indexWith(xyz(), testData("peer-samples/xyz/LiH.xyz"));
    ASSERT_EQ(file.source->frameCount(), 2u);
    EXPECT_EQ(file.source->particleCount(0), 25u);
    EXPECT_EQ(file.source->particleCount(1), 4u);
    EXPECT_EQ(file.source->timestep(1), 1); // no timestep in the file: the frame number
    EXPECT_FALSE(file.index().trailingProblem);

    const auto first = file.source->readFrame(0);
    EXPECT_EQ(first->positions[0], glm::dvec3(20.093355234, 13.75465358, 6.12428252));
    EXPECT_EQ(first->typeName(24), "H");
    const auto second = file.source->readFrame(1);
    ASSERT_EQ(second->size(), 4u);
    EXPECT_EQ(second->typeName(0), "Li");
    EXPECT_EQ(second->typeName(3), "H");
    EXPECT_EQ(second->positions[3], glm::dvec3(19.297242356, 14.22386672, 1.2752139));
    ASSERT_NE(second->column("myprop"), nullptr);
    EXPECT_EQ(second->column("myprop")->values[2], 1.12f);
    EXPECT_EQ(second->box.cellVector(1), glm::dvec3(0, 22, 0));
}

TEST(ExtendedXyzFormat, PlainXyzKeepsItsExtraNumericColumnAndHasNoBox) {
    const auto frame = onlyFrame(testData("peer-samples/xyz/pyridine_five.xyz"));
    ASSERT_EQ(frame->size(), 11u);
    EXPECT_TRUE(frame->box.isEmpty());
    EXPECT_FALSE(frame->box.periodic(0));
    EXPECT_EQ(frame->typeName(3), "N");
    EXPECT_EQ(frame->positions[3], glm::dvec3(-0.180226841, 0.360945118, 1.685965030));
    EXPECT_EQ(frame->typeNames, (std::vector<std::string>{"C", "N", "H"}));
    ASSERT_EQ(frame->columns.size(), 1u);
    EXPECT_EQ(frame->columns[0].name, "column5");
    EXPECT_EQ(frame->columns[0].values[10], 11.0f);
}

// The file is invalid on purpose (OVITO's test suite): a particle type of -1 is
// neither a LAMMPS type nor an atomic number, so it is refused, not loaded as a name.
TEST(ExtendedXyzFormat, NegativeNumericTypeIsRefusedNamingLineAndField) {
    const std::string path = testData("peer-samples/xyz/negative_atom_types.xyz");
    const Indexed file = indexWith(xyz(), path);
    const std::string message = errorOf([&] { file.source->readFrame(0); });
    EXPECT_THAT(message, HasSubstr("negative_atom_types.xyz:3"));
    EXPECT_THAT(message, HasSubstr("field 'species'"));
    EXPECT_THAT(message, HasSubstr("positive integer"));
    EXPECT_THAT(message, HasSubstr("'-1'"));
}

TEST(ExtendedXyzFormat, CommentKeysMayBeQuotedAndSpacedAndGiveTriclinicPartlyPeriodicBox) {
    TemporaryDirectory dir;
    const std::string path = dir.file("tri.xyz");
    writeFile(path, "2\n"
                    "note='say \"hi\"' Lattice = \"10 0 0 2 10 0 1 1 10\" Origin={1 2 3} "
                    "pbc=\"T T F\" Timestep=500 flag Properties = "
                    "id:I:1:species:S:1:pos:R:3:velo:R:3:mass:R:1\n"
                    "7 Ar 1.5 2.5 3.5 0.1 0.2 0.3 39.9\n"
                    "3 Kr 4 5 6 -1 -2 -3 83.8\n");
    const auto frame = onlyFrame(path);
    EXPECT_EQ(frame->timestep, 500);
    EXPECT_EQ(frame->box.origin(), glm::dvec3(1, 2, 3));
    EXPECT_EQ(frame->box.cellVector(0), glm::dvec3(10, 0, 0));
    EXPECT_EQ(frame->box.cellVector(1), glm::dvec3(2, 10, 0));
    EXPECT_EQ(frame->box.cellVector(2), glm::dvec3(1, 1, 10));
    EXPECT_EQ(frame->box.periodicity(), (std::array<bool, 3>{true, true, false}));
    EXPECT_EQ(frame->ids, (std::vector<std::int64_t>{7, 3}));
    ASSERT_TRUE(frame->hasVelocities());
    EXPECT_EQ(frame->velocities[1], glm::dvec3(-1, -2, -3));
    EXPECT_EQ(frame->positions[0], glm::dvec3(1.5, 2.5, 3.5));
    EXPECT_EQ(frame->column("mass")->values[1], 83.8f);
}

TEST(ExtendedXyzFormat, WholeNumberTimeGivesTheTimestep) {
    TemporaryDirectory dir;
    const std::string path = dir.file("t.xyz");
    writeFile(path, "1\nTime=250.000\nAr 0 0 0\n1\nstep=7 Time=3\nAr 0 0 0\n");
    const Indexed file = indexWith(xyz(), path);
    ASSERT_EQ(file.source->frameCount(), 2u);
    EXPECT_EQ(file.source->timestep(0), 250);
    EXPECT_EQ(file.source->timestep(1), 7); // step= wins over Time=
    EXPECT_EQ(file.source->readFrame(1)->timestep, 7);
}

TEST(ExtendedXyzFormat, KeyWordsInAFreeTextCommentAreNotKeys) {
    TemporaryDirectory dir;
    const std::string path = dir.file("free.xyz");
    writeFile(path, "1\nLattice constant 5.43, it's silicon \"Properties\nSi 0 0 0\n");
    const auto frame = onlyFrame(path);
    EXPECT_TRUE(frame->box.isEmpty());
    EXPECT_EQ(frame->typeName(0), "Si");
}

TEST(ExtendedXyzFormat, LatticeWithoutPbcIsPeriodicEverywhere) {
    TemporaryDirectory dir;
    const std::string path = dir.file("p.xyz");
    writeFile(path, "1\nLattice=\"3 0 0 0 4 0 0 0 5\"\nAr 1 1 1\n");
    const auto frame = onlyFrame(path);
    EXPECT_EQ(frame->box, Box::orthogonal({0, 0, 0}, {3, 4, 5}, {true, true, true}));
}

TEST(ExtendedXyzFormat, DuplicateIdIsRefusedNamingBothLines) {
    TemporaryDirectory dir;
    const std::string path = dir.file("dup.xyz");
    writeFile(path, "2\nProperties=species:S:1:pos:R:3:id:I:1\nAr 0 0 0 5\nAr 1 1 1 5\n");
    const Indexed file = indexWith(xyz(), path);
    const std::string message = errorOf([&] { file.source->readFrame(0); });
    EXPECT_THAT(message, HasSubstr("dup.xyz:4: field 'id'"));
    EXPECT_THAT(message, HasSubstr("line 3"));
}

TEST(ExtendedXyzFormat, TruncatedLastFrameIsLeftOutWithAWarning) {
    TemporaryDirectory dir;
    const std::string path = dir.file("cut.xyz");
    writeFile(path, "2\nframe 1\nAr 0 0 0\nAr 1 1 1\n2\nframe 2\nAr 0 0 0\n");
    const Indexed file = indexWith(xyz(), path);
    EXPECT_EQ(file.source->frameCount(), 1u);
    ASSERT_TRUE(file.index().trailingProblem);
    EXPECT_THAT(*file.index().trailingProblem, HasSubstr("cut.xyz:5"));
    EXPECT_THAT(*file.index().trailingProblem, HasSubstr("truncated"));
    EXPECT_EQ(file.source->readFrame(0)->size(), 2u);
}

TEST(ExtendedXyzFormat, IndexResumesWhereTheFileHadEndedWhenItGrew) {
    TemporaryDirectory dir;
    const std::string path = dir.file("grow.xyz");
    const std::string first = "1\na\nAr 0 0 0\n";
    writeFile(path, first + "1\nb\n"); // second frame still being written
    FrameIndex index = indexWith(xyz(), path).index();
    ASSERT_EQ(index.frames.size(), 1u);
    EXPECT_EQ(index.indexedBytes, first.size());
    EXPECT_EQ(index.indexedLines, 3u);

    writeFile(path, first + "1\nb\nKr 1 2 3\n");
    const Indexed grown = indexWith(xyz(), path, index);
    ASSERT_EQ(grown.source->frameCount(), 2u);
    EXPECT_FALSE(grown.index().trailingProblem);
    EXPECT_EQ(grown.index().frames[1].firstLine, 4u);
    EXPECT_EQ(grown.source->readFrame(1)->positions[0], glm::dvec3(1, 2, 3));
}

TEST(ExtendedXyzFormat, AtomCountSmallerThanTheRowsIsReported) {
    TemporaryDirectory dir;
    const std::string path = dir.file("small.xyz");
    writeFile(path, "1\n\nAr 0 0 0\nAr 1 1 1\n");
    const Indexed file = indexWith(xyz(), path);
    EXPECT_EQ(file.source->frameCount(), 1u);
    ASSERT_TRUE(file.index().trailingProblem);
    EXPECT_THAT(*file.index().trailingProblem, HasSubstr("small.xyz:4"));
    EXPECT_THAT(*file.index().trailingProblem, HasSubstr("disagree"));
}

TEST(ExtendedXyzFormat, AtomCountLargerThanTheRowsFailsOnTheRowThatIsNoAtom) {
    TemporaryDirectory dir;
    const std::string path = dir.file("large.xyz");
    writeFile(path, "3\n\nAr 0 0 0\nAr 1 1 1\n2\n\nAr 0 0 0\nAr 1 1 1\n");
    const Indexed file = indexWith(xyz(), path);
    const std::string message = errorOf([&] { file.source->readFrame(0); });
    EXPECT_THAT(message, HasSubstr("large.xyz:5"));
    EXPECT_THAT(message, HasSubstr("disagree"));
}

TEST(ExtendedXyzFormat, MalformedNumberNamesLineAndField) {
    TemporaryDirectory dir;
    const std::string path = dir.file("bad.xyz");
    writeFile(path, "2\n\nAr 0 0 0\nAr 1 1.0.0 1\n");
    const std::string message = errorOf([&] { indexWith(xyz(), path).source->readFrame(0); });
    EXPECT_THAT(message, HasSubstr("bad.xyz:4: field 'y': is not a number (value '1.0.0')"));
}

TEST(ExtendedXyzFormat, NonFiniteCoordinateIsRefused) {
    TemporaryDirectory dir;
    const std::string path = dir.file("nan.xyz");
    writeFile(path, "2\n\nAr 0 0 inf\nAr nan 1 1\n");
    const std::string message = errorOf([&] { indexWith(xyz(), path).source->readFrame(0); });
    EXPECT_THAT(message, HasSubstr("nan.xyz:3: field 'z': is not finite"));
}

TEST(ExtendedXyzFormat, RowWithWrongFieldCountForPropertiesIsRefused) {
    TemporaryDirectory dir;
    const std::string path = dir.file("fields.xyz");
    writeFile(path, "1\nProperties=species:S:1:pos:R:3:q:R:1\nAr 0 0 0\n");
    const std::string message = errorOf([&] { indexWith(xyz(), path).source->readFrame(0); });
    EXPECT_THAT(message, HasSubstr("fields.xyz:3: field 'q'"));
    EXPECT_THAT(message, HasSubstr("4 fields but 5"));
}

TEST(ExtendedXyzFormat, MalformedLatticeAndPropertiesAreRefused) {
    TemporaryDirectory dir;
    const std::string lattice = dir.file("lattice.xyz");
    writeFile(lattice, "1\nLattice=\"1 0 0 0 1 0 0 0\nAr 0 0 0\n");
    EXPECT_THAT(errorOf([&] { indexWith(xyz(), lattice).source->readFrame(0); }),
                HasSubstr("lattice.xyz:2: field 'Lattice': has an opening quote"));
    const std::string properties = dir.file("properties.xyz");
    writeFile(properties, "1\nProperties=species:S:1:pos:X:3\nAr 0 0 0\n");
    EXPECT_THAT(errorOf([&] { indexWith(xyz(), properties).source->readFrame(0); }),
                HasSubstr("properties.xyz:2: field 'Properties': has a malformed entry 'pos:X:3'"));
    const std::string flat = dir.file("flat.xyz");
    writeFile(flat, "1\nLattice=\"1 0 0 2 0 0 0 0 1\"\nAr 0 0 0\n");
    EXPECT_THAT(errorOf([&] { indexWith(xyz(), flat).source->readFrame(0); }),
                HasSubstr("spans no volume"));
}

// OpenBabel's "%PBC" extension: the cell vectors and the origin follow each frame's rows.
TEST(ExtendedXyzFormat, OpenBabelPbcBlockGivesEachFrameItsPeriodicBox) {
    const Indexed file = indexWith(xyz(), testData("samples/openbabel_pbc.xyz"));
    ASSERT_EQ(file.source->frameCount(), 2u);
    EXPECT_FALSE(file.index().trailingProblem);
    EXPECT_EQ(file.index().frames[1].firstLine, 12u);
    const auto first = file.source->readFrame(0);
    ASSERT_EQ(first->size(), 4u);
    EXPECT_EQ(first->typeName(1), "H");
    EXPECT_EQ(first->positions[3], glm::dvec3(-2.15666, 1.24515, 0));
    EXPECT_EQ(first->box, Box(glm::dvec3(-1, -0.5, 0.25),
                              glm::dmat3(2.4452, 0, 0, 0, 6, 0, 0.5, 0, 4), {true, true, true}));
    const auto second = file.source->readFrame(1);
    EXPECT_EQ(second->positions[0], glm::dvec3(0.01, 1.40272, 0));
    EXPECT_EQ(second->box,
              Box(glm::dvec3(0), glm::dmat3(2.5, 0, 0, 0, 6, 0, 0.5, 0, 4), {true, true, true}));
}

TEST(ExtendedXyzFormat, PbcBlockWithoutBlankLineOrFollowedByBlankLinesReads) {
    TemporaryDirectory dir;
    const std::string path = dir.file("tight.xyz");
    const std::string frame = "1\n%PBC\nAr 0 0 0\nVector1 1 0 0\nVector2 0 2 0\nVector3 0 0 3\n"
                              "Offset 0 0 0\n\n";
    writeFile(path, frame + frame);
    const Indexed file = indexWith(xyz(), path);
    ASSERT_EQ(file.source->frameCount(), 2u);
    EXPECT_EQ(file.source->readFrame(1)->box.cell(), glm::dmat3(1, 0, 0, 0, 2, 0, 0, 0, 3));
}

TEST(ExtendedXyzFormat, MalformedPbcBlockIsRefusedNamingLineAndField) {
    TemporaryDirectory dir;
    const auto errorFor = [&](const std::string& block) {
        const std::string path = dir.file("pbc.xyz");
        writeFile(path, "1\n%PBC\nAr 0 0 0\n\n" + block);
        return errorOf([&] { indexWith(xyz(), path).source->readFrame(0); });
    };
    EXPECT_THAT(errorFor("Vector1 1 0 0\nVector3 0 0 1\nOffset 0 0 0\n"),
                HasSubstr("pbc.xyz:6: field 'Vector2': is not the 'Vector2 x y z' line that %PBC "
                          "in the comment announces (value 'Vector3 0 0 1')"));
    EXPECT_THAT(errorFor("Vector1 1 0 0\nVector2 0 1 0\nVector3 0 0 1\n"),
                HasSubstr("pbc.xyz:8: file ends where the 'Offset x y z' line"));
    EXPECT_THAT(errorFor("Vector1 1 0 0\nVector2 0 1 nan\nVector3 0 0 1\nOffset 0 0 0\n"),
                HasSubstr("pbc.xyz:6: field 'Vector2': is not finite"));
    EXPECT_THAT(errorFor("Vector1 1 0 0\nVector2 0 1\nVector3 0 0 1\nOffset 0 0 0\n"),
                HasSubstr("pbc.xyz:6: field 'Vector2': is missing"));
    EXPECT_THAT(errorFor("Vector1 1 0 0\nVector2 2 0 0\nVector3 0 0 1\nOffset 0 0 0\n"),
                HasSubstr("pbc.xyz:8: field 'Vector3': the cell vectors span no volume"));
}

TEST(ExtendedXyzFormat, NegativeRadiusIsRefusedNamingLineAndField) {
    TemporaryDirectory dir;
    const std::string path = dir.file("radius.xyz");
    writeFile(path, "2\nProperties=species:S:1:pos:R:3:radius:R:1\nAr 0 0 0 1\nAr 1 1 1 -2\n");
    EXPECT_THAT(errorOf([&] { indexWith(xyz(), path).source->readFrame(0); }),
                HasSubstr("radius.xyz:4: field 'radius': is not a size (a finite number >= 0) "
                          "(value '-2')"));
}

TEST(ExtendedXyzFormat, EmptyFileIsAnError) {
    TemporaryDirectory dir;
    const std::string path = dir.file("empty.xyz");
    writeFile(path, "");
    EXPECT_THAT(errorOf([&] { indexWith(xyz(), path); }), HasSubstr("empty.xyz: byte 0: is empty"));
    writeFile(path, "\n  \n\n");
    EXPECT_THAT(errorOf([&] { indexWith(xyz(), path); }), HasSubstr("no frame"));
}

TEST(ExtendedXyzFormat, BinaryGarbageIsAnErrorNamingTheFirstLine) {
    TemporaryDirectory dir;
    const std::string path = dir.file("garbage.xyz");
    std::string garbage;
    for (int i = 0; i < 4096; ++i)
        garbage += static_cast<char>((i * 7919 + 13) % 256);
    writeFile(path, garbage);
    EXPECT_THAT(errorOf([&] { indexWith(xyz(), path); }), HasSubstr("garbage.xyz:1"));
}

TEST(ExtendedXyzFormat, CancelledIndexThrowsCancelled) {
    TemporaryDirectory dir;
    const std::string path = dir.file("c.xyz");
    writeFile(path, "1\n\nAr 0 0 0\n");
    RandomAccessFile file(path);
    FrameIndex index;
    ProgressToken progress;
    progress.cancel();
    EXPECT_THROW(xyz().index(file, path, index, progress), Cancelled);
}

TEST(ExtendedXyzFormat, IsRecognisedByExtensionOrContent) {
    EXPECT_TRUE(xyz().recognises("a/b/run.XYZ", ""));
    EXPECT_TRUE(xyz().recognises("run.extxyz.gz", ""));
    EXPECT_TRUE(xyz().recognises("run.txt", "2\ncomment\nAr 0 0 0\nAr 1 1 1\n"));
    EXPECT_FALSE(xyz().recognises("run.txt", "ITEM: TIMESTEP\n0\n"));
    EXPECT_FALSE(xyz().recognises("conf.gro", "title\n 1\n    1SOL     OW    1   0.1   0.2"));
    EXPECT_EQ(&detectFormat("x", "x.xyz", "1\n\nAr 0 0 0\n"), &xyz());
}
