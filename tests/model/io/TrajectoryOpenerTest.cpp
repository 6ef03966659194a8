#include "model/io/TrajectoryOpener.h"

#include "model/data/Error.h"
#include "model/io/FormatRegistry.h"
#include "model/io/TextParsing.h"

#include <QTemporaryDir>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <unistd.h>
#include <zlib.h>

namespace coalesce::model::io {
namespace {

namespace fs = std::filesystem;

// A minimal text format, so the opener is tested apart from the real readers:
//   FRAME <timestep> <count>
//   <id> <type> <x> <y> <z> <q>      (count lines)
// It counts its scans and where each began.
class TestFormat final : public TrajectoryFormat {
public:
    std::string_view name() const override { return "Test frames"; }
    std::string_view key() const override { return "test-frames"; }
    bool recognises(std::string_view, std::string_view head) const override {
        return head.starts_with("FRAME ");
    }

    void index(const RandomAccessFile& file, const std::string& displayName, FrameIndex& index,
               ProgressToken& progress) const override {
        scans.push_back(index.indexedBytes);
        const std::uint64_t size = file.size();
        progress.setTotal(size);
        const std::uint64_t base = index.indexedBytes;
        std::string text;
        file.read(base, size - base, text);
        std::size_t position = 0;
        std::uint64_t line = index.indexedLines + 1;
        // The next complete line, or false when the text ends without a newline.
        const auto nextLine = [&](std::string_view& out) {
            const std::size_t end = text.find('\n', position);
            if (end == std::string::npos)
                return false;
            out = std::string_view(text).substr(position, end - position);
            position = end + 1;
            ++line;
            return true;
        };
        while (position < text.size()) {
            const std::size_t start = position;
            const std::uint64_t startLine = line;
            std::string_view header;
            bool complete = nextLine(header);
            std::string_view rest = header;
            const bool isHeader = complete && nextToken(rest) == "FRAME";
            std::int64_t timestep = 0;
            std::uint64_t count = 0;
            if (complete && (!isHeader || !parseNumber(nextToken(rest), timestep) ||
                             !parseNumber(nextToken(rest), count))) {
                if (index.frames.empty())
                    throw Error("is not a test file",
                                ErrorContext::atLine(displayName, std::int64_t(startLine)));
                complete = false;
            }
            std::string_view atom;
            for (std::uint64_t i = 0; complete && i < count; ++i)
                complete = nextLine(atom);
            if (!complete) {
                index.trailingProblem = displayName + ":" + std::to_string(startLine) +
                                        ": the last frame is incomplete";
                break;
            }
            index.frames.push_back({base + start, position - start, startLine, timestep, count});
            index.indexedBytes = base + position;
            index.indexedLines = line - 1;
            progress.setDone(index.indexedBytes);
        }
    }

    ParticleFrame parse(std::string_view bytes, const FrameIndexEntry& entry,
                        const std::string& displayName) const override {
        LineReader lines(bytes, entry.firstLine, displayName);
        std::string_view header = lines.require("FRAME");
        nextToken(header);
        ParticleFrame frame;
        frame.timestep = requireNumber<std::int64_t>(nextToken(header), lines.here(), "a step");
        FloatColumn charge{"q", {}};
        for (std::uint64_t i = 0; i < entry.particleCount; ++i) {
            std::string_view atom = lines.require("an atom");
            frame.ids.push_back(
                requireNumber<std::int64_t>(nextToken(atom), lines.here("id"), "an id"));
            const std::string type(nextToken(atom));
            const auto known = std::find(frame.typeNames.begin(), frame.typeNames.end(), type);
            frame.typeIndices.push_back(std::uint32_t(known - frame.typeNames.begin()));
            if (known == frame.typeNames.end())
                frame.typeNames.push_back(type);
            glm::dvec3 p;
            for (const int axis : {0, 1, 2})
                p[axis] = requireFinite(nextToken(atom), lines.here(std::string(1, "xyz"[axis])));
            frame.positions.push_back(p);
            charge.values.push_back(float(requireFinite(nextToken(atom), lines.here("q"))));
        }
        frame.columns.push_back(std::move(charge));
        return frame;
    }

    mutable std::vector<std::uint64_t> scans; // indexedBytes at the start of each scan
};

std::string frameText(std::int64_t timestep, int particles,
                      const std::vector<std::string>& types = {"1"}) {
    std::string text = "FRAME " + std::to_string(timestep) + " " + std::to_string(particles) + "\n";
    for (int i = 0; i < particles; ++i)
        text += std::to_string(i + 1) + " " + types[i % types.size()] + " " + std::to_string(i) +
                ".5 " + std::to_string(timestep) + " 0.25 -1\n";
    return text;
}

std::string framesText(int first, int count, int particles = 50) {
    std::string text;
    for (int t = first; t < first + count; ++t)
        text += frameText(t, particles);
    return text;
}

std::string gzipped(const std::string& text) {
    z_stream stream{};
    EXPECT_EQ(deflateInit2(&stream, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY), Z_OK);
    std::string out(deflateBound(&stream, uLong(text.size())) + 64, '\0');
    stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
    stream.avail_in = uInt(text.size());
    stream.next_out = reinterpret_cast<Bytef*>(out.data());
    stream.avail_out = uInt(out.size());
    EXPECT_EQ(deflate(&stream, Z_FINISH), Z_STREAM_END);
    out.resize(stream.total_out);
    deflateEnd(&stream);
    return out;
}

void writeFile(const fs::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// Appends, then moves the mtime past the old one: appends within one clock tick of the
// first scan may keep the mtime, and these tests are about what the opener does next.
void appendLater(const fs::path& path, const std::string& bytes) {
    const auto before = fs::last_write_time(path);
    std::ofstream(path, std::ios::binary | std::ios::app) << bytes;
    fs::last_write_time(path, before + std::chrono::seconds(2));
}

std::size_t filesIn(const fs::path& folder, std::string_view suffix = "") {
    std::size_t count = 0;
    if (fs::exists(folder))
        for (const auto& entry : fs::directory_iterator(folder))
            count += entry.path().filename().string().ends_with(suffix);
    return count;
}

class TrajectoryOpenerTest : public ::testing::Test {
protected:
    fs::path root() const { return fs::path(dir_.path().toStdString()); }
    fs::path file(const std::string& name) const { return root() / name; }
    fs::path cache() const { return root() / "cache"; }

    OpenOptions options() const {
        OpenOptions o;
        o.cacheDirectory = cache();
        o.format = &format_;
        return o;
    }
    Trajectory open(const fs::path& path, OpenReport* report = nullptr) {
        ProgressToken progress;
        return openTrajectory(path.string(), progress, options(), report);
    }
    // The Error of opening `path` (with `o`), failing the test when it opens.
    Error openError(const fs::path& path, OpenOptions o) {
        ProgressToken progress;
        try {
            openTrajectory(path.string(), progress, o);
        } catch (const Error& error) {
            return error;
        }
        ADD_FAILURE() << path << " opened";
        return Error("opened");
    }
    Error openError(const fs::path& path) { return openError(path, options()); }

    QTemporaryDir dir_;
    TestFormat format_;
};

TEST_F(TrajectoryOpenerTest, OpenFillsTheTrajectoryFromTheIndexAndTheFirstFrame) {
    writeFile(file("a.test"), frameText(0, 6, {"10", "2", "Ar"}) + framesText(1, 2));
    OpenReport report;
    const Trajectory t = open(file("a.test"), &report);

    EXPECT_EQ(t.path, file("a.test").string());
    EXPECT_EQ(t.format, "Test frames");
    ASSERT_EQ(t.frameCount(), 3u);
    EXPECT_EQ(t.frames->timestep(2), 2);
    EXPECT_EQ(t.frames->particleCount(0), 6u);
    EXPECT_EQ(t.frames->readFrame(1)->positions[3], glm::dvec3(3.5, 1, 0.25));
    ASSERT_EQ(t.types.size(), 3u); // numbers by value, then names
    EXPECT_EQ(t.types[0].name, "2");
    EXPECT_EQ(t.types[1].name, "10");
    EXPECT_EQ(t.types[2].name, "Ar");
    EXPECT_EQ(t.columnNames, std::vector<std::string>{"q"});
    EXPECT_FALSE(t.hasVelocities);
    EXPECT_TRUE(t.warnings.empty());
    EXPECT_EQ(report.indexOrigin, IndexOrigin::Scanned);
    EXPECT_FALSE(report.gzip);
    EXPECT_EQ(report.readPath, file("a.test"));
}

TEST_F(TrajectoryOpenerTest, SecondOpenTakesTheIndexFromTheCache) {
    writeFile(file("a.test"), framesText(0, 4));
    open(file("a.test"));
    OpenReport report;
    const Trajectory again = open(file("a.test"), &report);
    EXPECT_EQ(report.indexOrigin, IndexOrigin::Cached);
    EXPECT_EQ(format_.scans.size(), 1u);
    ASSERT_EQ(again.frameCount(), 4u);
    EXPECT_EQ(again.frames->readFrame(3)->timestep, 3);
}

TEST_F(TrajectoryOpenerTest, AppendedFramesAreIndexedFromWhereTheLastScanEnded) {
    const std::string firstPart = framesText(0, 3);
    writeFile(file("a.test"), firstPart);
    open(file("a.test"));
    appendLater(file("a.test"), framesText(3, 2));

    OpenReport report;
    const Trajectory t = open(file("a.test"), &report);
    EXPECT_EQ(report.indexOrigin, IndexOrigin::Extended);
    EXPECT_EQ(format_.scans, (std::vector<std::uint64_t>{0, firstPart.size()}));
    ASSERT_EQ(t.frameCount(), 5u);
    EXPECT_EQ(t.frames->readFrame(4)->timestep, 4);
    EXPECT_EQ(t.frames->readFrame(2)->timestep, 2);
}

TEST_F(TrajectoryOpenerTest, ATruncatedLastFrameIsLeftOutWithAWarningAndCompletedByGrowth) {
    const std::string last = frameText(2, 50);
    writeFile(file("a.test"), framesText(0, 2) + last.substr(0, last.size() / 2));
    const Trajectory partial = open(file("a.test"));
    EXPECT_EQ(partial.frameCount(), 2u);
    ASSERT_EQ(partial.warnings.size(), 1u);
    EXPECT_NE(partial.warnings[0].find("incomplete"), std::string::npos) << partial.warnings[0];

    OpenReport cached;
    EXPECT_EQ(open(file("a.test"), &cached).warnings, partial.warnings); // kept in the cache
    EXPECT_EQ(cached.indexOrigin, IndexOrigin::Cached);

    appendLater(file("a.test"), last.substr(last.size() / 2));
    OpenReport report;
    const Trajectory complete = open(file("a.test"), &report);
    EXPECT_EQ(report.indexOrigin, IndexOrigin::Extended);
    EXPECT_EQ(complete.frameCount(), 3u);
    EXPECT_TRUE(complete.warnings.empty());
}

TEST_F(TrajectoryOpenerTest, AChangeInTheMiddleIsAFullRescan) {
    writeFile(file("a.test"), framesText(0, 3));
    open(file("a.test"));
    // Frame 1 gets more particles: the file grows, but not by appending.
    writeFile(file("a.test"), frameText(0, 50) + frameText(1, 80) + frameText(2, 50));
    appendLater(file("a.test"), "");

    OpenReport report;
    const Trajectory t = open(file("a.test"), &report);
    EXPECT_EQ(report.indexOrigin, IndexOrigin::Scanned);
    EXPECT_FALSE(report.indexCacheNote.empty());
    EXPECT_EQ(format_.scans, (std::vector<std::uint64_t>{0, 0}));
    ASSERT_EQ(t.frameCount(), 3u);
    EXPECT_EQ(t.frames->readFrame(1)->size(), 80u);
    EXPECT_EQ(t.frames->readFrame(2)->timestep, 2);
}

TEST_F(TrajectoryOpenerTest, ADamagedIndexCacheFileIsIgnored) {
    writeFile(file("a.test"), framesText(0, 3));
    open(file("a.test"));
    ASSERT_EQ(filesIn(cache() / "index"), 1u);
    for (const auto& entry : fs::directory_iterator(cache() / "index"))
        writeFile(entry.path(), "CoalIdx" + std::string(200, '\x01'));

    OpenReport report;
    const Trajectory t = open(file("a.test"), &report);
    EXPECT_EQ(report.indexOrigin, IndexOrigin::Scanned);
    EXPECT_NE(report.indexCacheNote, "");
    EXPECT_EQ(t.frameCount(), 3u);
    OpenReport repaired;
    open(file("a.test"), &repaired);
    EXPECT_EQ(repaired.indexOrigin, IndexOrigin::Cached);
}

TEST_F(TrajectoryOpenerTest, WithoutTheIndexCacheEveryOpenScansAndNothingIsWritten) {
    writeFile(file("a.test"), framesText(0, 2));
    OpenOptions o = options();
    o.useIndexCache = false;
    ProgressToken progress;
    openTrajectory(file("a.test").string(), progress, o);
    openTrajectory(file("a.test").string(), progress, o);
    EXPECT_EQ(format_.scans.size(), 2u);
    EXPECT_EQ(filesIn(cache() / "index"), 0u);
}

TEST_F(TrajectoryOpenerTest, GzipIsInflatedOnceAndTheCopyReused) {
    writeFile(file("a.test.gz"), gzipped(framesText(0, 3)));
    OpenReport first;
    const Trajectory t = open(file("a.test.gz"), &first);
    EXPECT_TRUE(first.gzip);
    EXPECT_TRUE(first.inflated);
    EXPECT_EQ(first.readPath.parent_path(), cache() / "inflated");
    EXPECT_EQ(t.path, file("a.test.gz").string());
    ASSERT_EQ(t.frameCount(), 3u);
    EXPECT_EQ(t.frames->readFrame(2)->timestep, 2);

    OpenReport second;
    open(file("a.test.gz"), &second);
    EXPECT_TRUE(second.gzip);
    EXPECT_FALSE(second.inflated);
    EXPECT_EQ(second.readPath, first.readPath);
    EXPECT_EQ(second.indexOrigin, IndexOrigin::Cached);
    EXPECT_EQ(filesIn(cache() / "inflated"), 1u);
}

TEST_F(TrajectoryOpenerTest, GzipIsRecognisedByItsBytesNotItsName) {
    writeFile(file("plain-name.test"), gzipped(framesText(0, 2)));
    OpenReport report;
    EXPECT_EQ(open(file("plain-name.test"), &report).frameCount(), 2u);
    EXPECT_TRUE(report.gzip);
}

TEST_F(TrajectoryOpenerTest, AChangedGzipFileIsInflatedAgain) {
    writeFile(file("a.test.gz"), gzipped(framesText(0, 2)));
    open(file("a.test.gz"));
    writeFile(file("a.test.gz"), gzipped(framesText(0, 5)));
    appendLater(file("a.test.gz"), "");
    OpenReport report;
    EXPECT_EQ(open(file("a.test.gz"), &report).frameCount(), 5u);
    EXPECT_TRUE(report.inflated);
}

TEST_F(TrajectoryOpenerTest, ACancelledInflateLeavesNothingThatIsTrustedLater) {
    writeFile(file("a.test.gz"), gzipped(framesText(0, 3)));
    ProgressToken cancelled;
    cancelled.cancel();
    EXPECT_THROW(openTrajectory(file("a.test.gz").string(), cancelled, options()), Cancelled);
    EXPECT_EQ(filesIn(cache() / "inflated"), 0u);

    OpenReport report;
    EXPECT_EQ(open(file("a.test.gz"), &report).frameCount(), 3u);
    EXPECT_TRUE(report.inflated);
}

TEST_F(TrajectoryOpenerTest, ACorruptGzipIsAnErrorNamingTheUserFileAndTheByteOffset) {
    const std::string compressed = gzipped(framesText(0, 20));
    writeFile(file("a.test.gz"), compressed.substr(0, compressed.size() / 2));
    const Error error = openError(file("a.test.gz"));
    EXPECT_EQ(error.context().file, file("a.test.gz").string());
    EXPECT_EQ(error.context().byteOffset, std::int64_t(compressed.size() / 2));
    EXPECT_EQ(std::string(error.what()).find(cache().string()), std::string::npos) << error.what();
    EXPECT_EQ(filesIn(cache() / "inflated"), 0u);
}

TEST_F(TrajectoryOpenerTest, ErrorsInAGzipTrajectoryNameTheUserFile) {
    std::string text = framesText(0, 3);
    text.replace(text.rfind("-1\n"), 2, "xx"); // a bad charge in the last frame
    writeFile(file("a.test.gz"), gzipped(text));
    const Trajectory t = open(file("a.test.gz"));
    try {
        t.frames->readFrame(2);
        FAIL() << "frame 2 parsed";
    } catch (const Error& error) {
        EXPECT_EQ(error.context().file, file("a.test.gz").string());
        EXPECT_EQ(error.context().line, 153); // 3 frames of 51 lines
        EXPECT_EQ(error.context().field, "q");
    }
}

TEST_F(TrajectoryOpenerTest, InflatedCopiesAreBoundedByTheLimit) {
    const std::string text = framesText(0, 3);
    writeFile(file("a.test.gz"), gzipped(text));
    writeFile(file("b.test.gz"), gzipped(text));
    OpenOptions o = options();
    o.inflatedCopiesLimitBytes = text.size() * 3 / 2; // room for one copy
    ProgressToken progress;
    openTrajectory(file("a.test.gz").string(), progress, o);
    OpenReport report;
    const Trajectory b = openTrajectory(file("b.test.gz").string(), progress, o, &report);
    EXPECT_EQ(report.inflatedCopiesRemoved, 1u);
    EXPECT_EQ(filesIn(cache() / "inflated"), 1u);
    EXPECT_TRUE(fs::exists(report.readPath));
    EXPECT_EQ(b.frames->readFrame(1)->timestep, 1);

    OpenReport again;
    openTrajectory(file("a.test.gz").string(), progress, o, &again);
    EXPECT_TRUE(again.inflated); // its copy was the one removed
}

TEST_F(TrajectoryOpenerTest, AMissingFileIsAnErrorNamingIt) {
    const Error error = openError(file("nothing.test"));
    EXPECT_EQ(error.context().file, file("nothing.test").string());
    EXPECT_NE(error.message().find("No such file"), std::string::npos) << error.what();
}

TEST_F(TrajectoryOpenerTest, ADirectoryIsAnError) {
    fs::create_directories(file("folder"));
    const Error error = openError(file("folder"));
    EXPECT_EQ(error.context().file, file("folder").string());
    EXPECT_NE(error.message().find("directory"), std::string::npos) << error.what();
}

TEST_F(TrajectoryOpenerTest, AnEmptyFileIsAnError) {
    writeFile(file("empty.test"), "");
    const Error error = openError(file("empty.test"));
    EXPECT_EQ(error.context().file, file("empty.test").string());
    EXPECT_EQ(error.message(), "is empty");
}

TEST_F(TrajectoryOpenerTest, AnUnreadableFileIsAnError) {
    if (::geteuid() == 0)
        GTEST_SKIP() << "root reads files without read permission";
    writeFile(file("locked.test"), framesText(0, 1));
    fs::permissions(file("locked.test"), fs::perms::none);
    const Error error = openError(file("locked.test"));
    EXPECT_EQ(error.context().file, file("locked.test").string());
    EXPECT_NE(error.message().find("Permission denied"), std::string::npos) << error.what();
}

TEST_F(TrajectoryOpenerTest, BinaryGarbageIsRefusedListingTheReadableFormats) {
    std::string garbage;
    for (int i = 0; i < 5000; ++i)
        garbage += static_cast<char>((i * 131 + 7) % 256);
    writeFile(file("garbage.bin"), garbage);
    OpenOptions o = options();
    o.format = nullptr; // detect among the registered formats
    const Error error = openError(file("garbage.bin"), o);
    EXPECT_EQ(error.context().file, file("garbage.bin").string());
    EXPECT_NE(error.message().find("not in a format Coalesce reads (known: "), std::string::npos)
        << error.what();
    for (const TrajectoryFormat* format : allFormats())
        EXPECT_NE(error.message().find(std::string(format->name())), std::string::npos)
            << error.what();
}

TEST_F(TrajectoryOpenerTest, AFileWithoutACompleteFrameIsAnError) {
    const std::string frame = frameText(0, 50);
    writeFile(file("half.test"), frame.substr(0, frame.size() / 2));
    const Error error = openError(file("half.test"));
    EXPECT_EQ(error.context().file, file("half.test").string());
    EXPECT_NE(error.message().find("no complete frame"), std::string::npos) << error.what();
    EXPECT_NE(error.message().find("incomplete"), std::string::npos) << error.what();
}

TEST_F(TrajectoryOpenerTest, AFileDeletedWhileOpenKeepsWorking) {
    writeFile(file("a.test"), framesText(0, 3));
    const Trajectory t = open(file("a.test"));
    fs::remove(file("a.test"));
    EXPECT_EQ(t.frames->readFrame(2)->timestep, 2);
}

TEST_F(TrajectoryOpenerTest, AFileTruncatedWhileOpenGivesAReadErrorNamingIt) {
    writeFile(file("a.test"), framesText(0, 3));
    const Trajectory t = open(file("a.test"));
    fs::resize_file(file("a.test"), fs::file_size(file("a.test")) / 2);
    EXPECT_EQ(t.frames->readFrame(0)->timestep, 0);
    try {
        t.frames->readFrame(2);
        FAIL() << "frame 2 read";
    } catch (const Error& error) {
        EXPECT_EQ(error.context().file, file("a.test").string());
        EXPECT_NE(error.message().find("truncated"), std::string::npos) << error.what();
    }
}

// End to end with the registered LAMMPS reader on the real files of tests/data.
class TrajectoryOpenerLammpsTest : public TrajectoryOpenerTest {
protected:
    void SetUp() override {
        if (!formatByKey("lammps-dump"))
            GTEST_SKIP() << "the LAMMPS dump format is not registered";
    }
    Trajectory openData(const std::string& relative, OpenReport* report = nullptr) {
        OpenOptions o;
        o.cacheDirectory = cache();
        ProgressToken progress;
        return openTrajectory(std::string(COALESCE_TEST_DATA_DIR) + "/" + relative, progress, o,
                              report);
    }
};

TEST_F(TrajectoryOpenerLammpsTest, DevSmallGzipOpensAndReopensFromTheCaches) {
    OpenReport first;
    const Trajectory t = openData("dev-small/traj.dump.gz", &first);
    EXPECT_EQ(t.format, "LAMMPS dump");
    EXPECT_TRUE(first.gzip);
    ASSERT_EQ(t.frameCount(), 101u);
    EXPECT_EQ(t.frames->particleCount(100), 4096u);
    EXPECT_EQ(t.frames->timestep(1) - t.frames->timestep(0), 1600);
    ASSERT_EQ(t.types.size(), 1u);
    EXPECT_EQ(t.types[0].name, "1");
    EXPECT_TRUE(t.hasVelocities);
    EXPECT_TRUE(t.warnings.empty());
    EXPECT_EQ(t.frames->readFrame(100)->size(), 4096u);

    OpenReport second;
    EXPECT_EQ(openData("dev-small/traj.dump.gz", &second).frameCount(), 101u);
    EXPECT_FALSE(second.inflated);
    EXPECT_EQ(second.indexOrigin, IndexOrigin::Cached);
}

TEST_F(TrajectoryOpenerLammpsTest, PeerSamplesOpenOrWarn) {
    EXPECT_GT(openData("peer-samples/lammps/animation.dump.gz").frameCount(), 1u);
    EXPECT_GT(openData("peer-samples/lammps/animation1.dump").frameCount(), 0u);
    const Trajectory partial = openData("peer-samples/lammps/animation1_partial.dump");
    EXPECT_GT(partial.frameCount(), 0u);
    EXPECT_FALSE(partial.warnings.empty());
}

TEST_F(TrajectoryOpenerLammpsTest, DumpWithoutIdsOpensWithItsNoticesAmongTheWarnings) {
    const Trajectory t = openData("peer-samples/lammps/frank_read.dump.gz");
    ASSERT_EQ(t.frameCount(), 1u);
    ASSERT_EQ(t.types.size(), 1u);
    EXPECT_EQ(t.types[0].name, "1");
    ASSERT_EQ(t.warnings.size(), 2u);
    EXPECT_NE(t.warnings[0].find("numbered 1..N in row order"), std::string::npos) << t.warnings[0];
    EXPECT_NE(t.warnings[1].find("every particle gets type 1"), std::string::npos) << t.warnings[1];
}

TEST_F(TrajectoryOpenerLammpsTest, EachFormatTellsItsLengthUnit) {
    EXPECT_EQ(openData("peer-samples/lammps/animation1.dump").lengthUnit(), LengthUnit::Sigma);
    EXPECT_EQ(openData("peer-samples/xyz/LiH.xyz").lengthUnit(), LengthUnit::Angstrom);
    EXPECT_EQ(openData("peptide_in_water.gro").lengthUnit(), LengthUnit::Nanometre);
}

TEST_F(TrajectoryOpenerLammpsTest, ALammpsDumpWithElementTypesIsInAngstrom) {
    writeFile(file("argon.dump"), "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\n"
                                  "ITEM: BOX BOUNDS pp pp pp\n0 10\n0 10\n0 10\n"
                                  "ITEM: ATOMS id element x y z\n1 Ar 1 1 1\n2 Ar 4 4 4\n");
    ProgressToken progress;
    OpenOptions o;
    o.cacheDirectory = cache();
    const Trajectory t = openTrajectory(file("argon.dump").string(), progress, o);
    EXPECT_EQ(t.lengthUnit(), LengthUnit::Angstrom);
    EXPECT_DOUBLE_EQ(t.types[0].radius, 1.88);
}

TEST_F(TrajectoryOpenerLammpsTest, AGromacsFileGetsElementRadiiInNanometres) {
    const Trajectory t = openData("peptide_in_water.gro");
    const auto radiusOf = [&](const char* name) { return t.types[*t.types.find(name)].radius; };
    EXPECT_DOUBLE_EQ(radiusOf("OW"), 0.152);
    EXPECT_DOUBLE_EQ(radiusOf("HW1"), 0.12);
    EXPECT_DOUBLE_EQ(radiusOf("CA"), 0.17);
    EXPECT_DOUBLE_EQ(radiusOf("CA (Ca)"), 0.231);
    EXPECT_DOUBLE_EQ(t.types[*t.types.find("NA (Na)")].mass, 22.990);
    EXPECT_EQ(t.types.element(*t.types.find("CL")), "Cl");
}

} // namespace
} // namespace coalesce::model::io
