// The results file of a cluster run: exact round trips of a real run of the dev trajectory and
// of a small hand-made one, refusal of every single-byte change and every truncation, newer
// versions, stamp mismatches, atomic writes; and the checked encoded-frame access of
// ClusterLabelSeries that the reader relies on.
#include "model/io/ClusterRunFile.h"

#include "algorithms/ClusterAnalysis.h"
#include "algorithms/ClusterRunRequest.h"
#include "model/data/Error.h"
#include "tests/support/DevTrajectory.h"
#include "tests/support/FileBytes.h"

#include <QTemporaryDir>
#include <bit>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <limits>
#include <optional>
#include <sys/resource.h>

using namespace coalesce;
using model::io::readClusterRunFile;
using model::io::TrajectoryStamp;
using model::io::writeClusterRunFile;

namespace {

using tests::readFileBytes;
using tests::writeFileBytes;

// Changes one byte in place (rewriting whole files per case is slow: ext4 flushes a file that
// was truncated and rewritten when it is closed).
void setByte(const std::string& path, std::size_t at, char value) {
    std::fstream file(path, std::ios::binary | std::ios::in | std::ios::out);
    file.seekp(static_cast<std::streamoff>(at));
    file.put(value);
}

// The Error reading `path` gives, if it gives one.
std::optional<model::Error> refusalOf(const std::string& path) {
    try {
        readClusterRunFile(path);
    } catch (const model::Error& e) {
        return e;
    }
    return std::nullopt;
}

// The whole dev trajectory under the geometric criterion: nucleation, merges, evaporation and
// flow groups over 101 frames with one particle set.
const model::ClusterRun& devRun() {
    static const std::shared_ptr<const model::ClusterRun> run = [] {
        const auto dev = tests::openDevTrajectory();
        model::ProgressToken progress;
        return algorithms::ClusterAnalysis::run(dev->trajectory, dev->trajectory.types,
                                                {algorithms::ClusterRunRequest::parse(
                                                    "geometric:cutoff=1.5,neighbours=4,name=tw")},
                                                {}, progress)
            .at(0);
    }();
    return *run;
}

const std::string& devPath() {
    static const std::string path = std::string(COALESCE_TEST_DATA_DIR) + "/dev-small/traj.dump.gz";
    return path;
}

model::ClusterRecord record(std::uint32_t cluster, std::uint32_t size, double seed) {
    model::ClusterRecord r;
    r.cluster = cluster;
    r.size = size;
    r.mass = seed;
    r.centre = {seed, -0.0, 1e-310}; // a negative zero and a subnormal must survive
    r.radiusOfGyration = std::sqrt(seed);
    r.ellipsoid.axes = glm::dmat3(1.0);
    r.ellipsoid.axes[2][1] = std::numeric_limits<double>::quiet_NaN();
    r.ellipsoid.radii = {3 * seed, 2 * seed, seed};
    r.spanningAxes = std::uint8_t(cluster % 8);
    return r;
}

// Three frames; the particle set changes at frame 2, so frames 0 and 1 share their IDs.
model::ClusterRun smallRun(const std::string& parameters = "cutoff=1.5,neighbours=4") {
    model::ClusterLabelSeries labels;
    labels.append(std::vector<std::int64_t>{10, 20, 30, 40},
                  model::ClusterLabels::fromLabels({1, 1, 0, 2}, 2));
    labels.append(std::vector<std::int64_t>{40, 30, 20, 10}, // same set, other order
                  model::ClusterLabels::fromLabels({0, 1, 1, 1}, 1));
    labels.append(std::vector<std::int64_t>{10, 20, 50},
                  model::ClusterLabels::fromLabels({0, 1, 1}, 1));
    std::vector<model::ClusterProperties> properties;
    properties.emplace_back(std::vector{record(1, 2, 1.25), record(2, 1, 7.0)}, "small");
    properties.emplace_back(std::vector{record(1, 3, 2.5)}, "small");
    properties.emplace_back(std::vector{record(1, 2, 3.75)}, "small");
    using Kind = model::TrackEventKind;
    model::TrackEventList events;
    events.add(0, Kind::Birth, {}, {0});
    events.add(0, Kind::Birth, {}, {1});
    events.add(1, Kind::Merge, {0, 1}, {0});
    events.add(2, Kind::Continuation, {0}, {0});
    model::ClusterTracks tracks({{0, 1}, {0}, {0}}, {0, 0}, {{2, 3, 2}, {1}}, std::move(events));
    model::FlowGroupList groups;
    groups.add(0, 1, 0, 2, std::vector<std::int64_t>{30});
    groups.add(1, 0, 0, 1, std::vector<std::int64_t>{40});
    model::FlowGroups flows(std::move(groups), {0, 0},
                            {{{0, 0, 0, 0}, {1, 1, 1, 0}, {0, 0, 0, 1}}, {{1, 0, 0, 1}}});
    // Outside the box and a negative zero: what the analysis computed, bit for bit.
    model::FlowGroupPositions positions(model::HugePageVector<model::FlowGroupPlace>{
        {{1.25, -0.0, 48.5}, {-0.75, 2.0, 1e-310}}, {{7.0, 7.5, 8.0}, {2.5, 3.0, 3.5}}});
    model::NucleationRate rate{true,
                               0,
                               2,
                               0.25,
                               1000.0,
                               0.00025,
                               0.98,
                               "clusters / (length^3 · timestep)",
                               "longest window with r² ≥ 0.9"};
    model::CriticalSize critical{true, 2.5, {{1, 0, 1, 0}, {2, 1, 0, 0}}};
    model::MfptRate mfpt{.found = true,
                         .passageTimes = {{1, 0.0}, {2, 0.0}, {3, 0.5}},
                         .firstSize = 2,
                         .lastSize = 3,
                         .tauJ = 0.625,
                         .c = 1.75,
                         .criticalSize = 2.4,
                         .volume = 1000.0,
                         .rate = 0.0016,
                         .rSquared = 0.97,
                         .unit = "1 / (length^3 · timestep)",
                         .windowRule = "sizes up to ceil(2 n*)"};
    model::Observables observables(
        2,
        {{0, 0.0, {{1, 1}, {2, 1}}, 1, 2}, {100, 0.5, {{3, 1}}, 1, 3}, {200, 1.0, {{2, 1}}, 1, 2}},
        rate, critical, mfpt);
    model::ClusterRunInfo info{"small", "geometric", parameters,  "geometric d=1.5 n≥4",
                               true,    "dt=0.005",  "small.dump"};
    return model::ClusterRun(std::move(info), {0, 100, 200}, std::move(labels),
                             std::move(properties), std::move(tracks), std::move(flows),
                             std::move(positions), std::move(observables));
}

const TrajectoryStamp kSmallStamp{"small.dump", "/data/small.dump", 12'345,
                                  1'796'119'200'000'000'000, 3};

// Doubles compared bit for bit, so NaN and -0.0 count as stored exactly.
std::vector<std::uint64_t> bitsOf(const model::ClusterRecord& r) {
    std::vector<std::uint64_t> bits{r.cluster, r.size, r.spanningAxes,
                                    std::bit_cast<std::uint64_t>(r.mass),
                                    std::bit_cast<std::uint64_t>(r.radiusOfGyration)};
    const auto add = [&](const glm::dvec3& v) {
        for (int i = 0; i < 3; ++i)
            bits.push_back(std::bit_cast<std::uint64_t>(v[i]));
    };
    add(r.centre);
    add(r.ellipsoid.radii);
    for (int c = 0; c < 3; ++c)
        add(r.ellipsoid.axes[c]);
    return bits;
}

std::uint64_t bits(double value) {
    return std::bit_cast<std::uint64_t>(value);
}

void expectSameRun(const model::ClusterRun& a, const model::ClusterRun& b) {
    EXPECT_EQ(a.info().name, b.info().name);
    EXPECT_EQ(a.info().kind, b.info().kind);
    EXPECT_EQ(a.info().parameters, b.info().parameters);
    EXPECT_EQ(a.info().title, b.info().title);
    EXPECT_EQ(a.info().molecules, b.info().molecules);
    EXPECT_EQ(a.info().observableParameters, b.info().observableParameters);
    EXPECT_EQ(a.info().trajectoryPath, b.info().trajectoryPath);
    ASSERT_EQ(a.timesteps(), b.timesteps());
    for (std::size_t f = 0; f < a.frameCount(); ++f) {
        const auto fa = a.labels().frame(f);
        const auto fb = b.labels().frame(f);
        EXPECT_EQ(*fa.ids, *fb.ids) << "frame " << f;
        EXPECT_EQ(fa.labels.labels(), fb.labels.labels()) << "frame " << f;
        EXPECT_EQ(fa.labels.sizes(), fb.labels.sizes()) << "frame " << f;
        ASSERT_EQ(a.properties(f).clusterCount(), b.properties(f).clusterCount());
        for (std::size_t k = 0; k < a.properties(f).clusterCount(); ++k)
            EXPECT_EQ(bitsOf(a.properties(f).clusters()[k]), bitsOf(b.properties(f).clusters()[k]))
                << "frame " << f << " cluster " << k + 1;
        const auto ta = a.tracks().tracksOfFrame(f);
        const auto tb = b.tracks().tracksOfFrame(f);
        EXPECT_TRUE(std::equal(ta.begin(), ta.end(), tb.begin(), tb.end())) << "frame " << f;
    }
    // Tracks, events, flow groups and counts as a whole.
    EXPECT_TRUE(a.tracks() == b.tracks());
    EXPECT_TRUE(a.flowGroups() == b.flowGroups());
    ASSERT_EQ(a.flowGroupPositions().size(), b.flowGroupPositions().size());
    for (std::size_t g = 0; g < a.flowGroupPositions().size(); ++g)
        for (const auto end : {&model::FlowGroupPlace::departure, &model::FlowGroupPlace::arrival})
            for (int i = 0; i < 3; ++i)
                EXPECT_EQ(bits((a.flowGroupPositions()[g].*end)[i]),
                          bits((b.flowGroupPositions()[g].*end)[i]))
                    << "flow group " << g;
    const model::Observables& oa = a.observables();
    const model::Observables& ob = b.observables();
    EXPECT_EQ(oa.threshold(), ob.threshold());
    ASSERT_EQ(oa.frames().size(), ob.frames().size());
    for (std::size_t f = 0; f < oa.frames().size(); ++f) {
        EXPECT_EQ(oa.frames()[f].timestep, ob.frames()[f].timestep);
        EXPECT_EQ(bits(oa.frames()[f].time), bits(ob.frames()[f].time));
        EXPECT_EQ(oa.frames()[f].sizeDistribution, ob.frames()[f].sizeDistribution);
        EXPECT_EQ(oa.frames()[f].clustersAtThreshold, ob.frames()[f].clustersAtThreshold);
        EXPECT_EQ(oa.frames()[f].largestCluster, ob.frames()[f].largestCluster);
    }
    const model::NucleationRate& ra = oa.nucleationRate();
    const model::NucleationRate& rb = ob.nucleationRate();
    EXPECT_EQ(ra.found, rb.found);
    EXPECT_EQ(ra.firstFrame, rb.firstFrame);
    EXPECT_EQ(ra.lastFrame, rb.lastFrame);
    EXPECT_EQ(bits(ra.slope), bits(rb.slope));
    EXPECT_EQ(bits(ra.volume), bits(rb.volume));
    EXPECT_EQ(bits(ra.rate), bits(rb.rate));
    EXPECT_EQ(bits(ra.rSquared), bits(rb.rSquared));
    EXPECT_EQ(ra.unit, rb.unit);
    EXPECT_EQ(ra.windowRule, rb.windowRule);
    const model::CriticalSize& ca = oa.criticalSize();
    const model::CriticalSize& cb = ob.criticalSize();
    EXPECT_EQ(ca.found, cb.found);
    EXPECT_EQ(bits(ca.size), bits(cb.size));
    ASSERT_EQ(ca.perSize.size(), cb.perSize.size());
    for (std::size_t i = 0; i < ca.perSize.size(); ++i) {
        EXPECT_EQ(ca.perSize[i].size, cb.perSize[i].size);
        EXPECT_EQ(ca.perSize[i].grew, cb.perSize[i].grew);
        EXPECT_EQ(ca.perSize[i].unchanged, cb.perSize[i].unchanged);
        EXPECT_EQ(ca.perSize[i].shrank, cb.perSize[i].shrank);
    }
    const model::MfptRate& ma = oa.mfpt();
    const model::MfptRate& mb = ob.mfpt();
    EXPECT_EQ(ma.found, mb.found);
    ASSERT_EQ(ma.passageTimes.size(), mb.passageTimes.size());
    for (std::size_t i = 0; i < ma.passageTimes.size(); ++i) {
        EXPECT_EQ(ma.passageTimes[i].size, mb.passageTimes[i].size);
        EXPECT_EQ(bits(ma.passageTimes[i].time), bits(mb.passageTimes[i].time));
    }
    EXPECT_EQ(ma.firstSize, mb.firstSize);
    EXPECT_EQ(ma.lastSize, mb.lastSize);
    for (const auto field :
         {&model::MfptRate::tauJ, &model::MfptRate::c, &model::MfptRate::criticalSize,
          &model::MfptRate::volume, &model::MfptRate::rate, &model::MfptRate::rSquared})
        EXPECT_EQ(bits(ma.*field), bits(mb.*field));
    EXPECT_EQ(ma.unit, mb.unit);
    EXPECT_EQ(ma.windowRule, mb.windowRule);
}

class ClusterRunFileTest : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(dir_.isValid()); }
    std::string pathOf(const std::string& name) const {
        return dir_.filePath(QString::fromStdString(name)).toStdString();
    }
    std::string writeSmall(const std::string& name = "small.coalesce-run") const {
        const std::string path = pathOf(name);
        writeClusterRunFile(smallRun(), kSmallStamp, path);
        return path;
    }

    QTemporaryDir dir_;
};

TEST_F(ClusterRunFileTest, RealRunRoundTripsExactlyWithItsStamp) {
    const model::ClusterRun& run = devRun();
    ASSERT_EQ(run.frameCount(), 101u);
    ASSERT_GT(run.tracks().trackCount(), 10u);
    ASSERT_FALSE(run.flowGroups().groups().empty());
    const TrajectoryStamp stamp = model::io::stampOf(devPath(), run.frameCount());
    const std::string path = pathOf("tw.coalesce-run");
    writeClusterRunFile(run, stamp, path);

    const model::io::ClusterRunFileContents read = readClusterRunFile(path);
    expectSameRun(run, *read.run);
    EXPECT_EQ(read.stamp, stamp);
    // One particle set throughout: stored once, shared by every frame read back.
    for (std::size_t f = 1; f < read.run->frameCount(); ++f)
        EXPECT_EQ(read.run->labels().frame(f).ids, read.run->labels().frame(0).ids);
}

TEST_F(ClusterRunFileTest, SmallRunRoundTripsBitForBitAndSharesIdsWhereTheSetRepeats) {
    const model::ClusterRun run = smallRun();
    const model::io::ClusterRunFileContents read = readClusterRunFile(writeSmall());
    expectSameRun(run, *read.run);
    EXPECT_EQ(read.stamp, kSmallStamp);
    EXPECT_EQ(read.run->labels().frame(0).ids, read.run->labels().frame(1).ids);
    EXPECT_NE(read.run->labels().frame(1).ids, read.run->labels().frame(2).ids);
    EXPECT_EQ(*read.run->labels().frame(2).ids, (std::vector<std::int64_t>{10, 20, 50}));
}

TEST_F(ClusterRunFileTest, EverySingleByteChangeOfASmallFileIsRefused) {
    const std::string original = readFileBytes(writeSmall());
    const std::string damaged = pathOf("damaged");
    writeFileBytes(damaged, original);
    // One change per byte, off by one bit or by all bits: every byte lies under a CRC-32,
    // which catches any change of up to 32 consecutive bits, so these stand for all.
    for (std::size_t at = 0; at < original.size(); ++at) {
        const unsigned char flip = at % 2 == 0 ? 0x01 : 0xff;
        setByte(damaged, at, static_cast<char>(original[at] ^ flip));
        const std::optional<model::Error> error = refusalOf(damaged);
        setByte(damaged, at, original[at]);
        ASSERT_TRUE(error) << "byte " << at << " xor " << int(flip) << " was accepted";
        EXPECT_EQ(error->context().file, damaged);
        EXPECT_GE(error->context().byteOffset, 0) << error->what();
        EXPECT_FALSE(error->context().field.empty()) << error->what();
    }
}

TEST_F(ClusterRunFileTest, ByteChangesSpreadOverARealRunAreRefused) {
    const std::string path = pathOf("tw.coalesce-run");
    writeClusterRunFile(devRun(), model::io::stampOf(devPath(), devRun().frameCount()), path);
    const std::string original = readFileBytes(path);
    ASSERT_GT(original.size(), 10'000u);
    std::vector<std::size_t> offsets;
    for (std::size_t at = 0; at < 64; ++at) // the fixed header and the JSON's start
        offsets.push_back(at);
    for (std::size_t k = 0; k < 200; ++k) // across the sections
        offsets.push_back(64 + k * (original.size() - 64 - 148) / 200);
    for (std::size_t at = original.size() - 148; at < original.size(); ++at) // the table
        offsets.push_back(at);
    for (const std::size_t at : offsets) {
        setByte(path, at, static_cast<char>(original[at] ^ 0x10));
        EXPECT_TRUE(refusalOf(path)) << "byte " << at << " was accepted";
        setByte(path, at, original[at]);
    }
    EXPECT_NO_THROW(readClusterRunFile(path)); // the changes were undone
}

TEST_F(ClusterRunFileTest, TruncationAtEveryLengthIsRefused) {
    const std::string truncated = writeSmall();
    for (auto length = std::filesystem::file_size(truncated); length-- > 0;) {
        std::filesystem::resize_file(truncated, length);
        const std::optional<model::Error> error = refusalOf(truncated);
        ASSERT_TRUE(error) << "truncated to " << length << " bytes was accepted";
        EXPECT_EQ(error->context().file, truncated);
    }
}

TEST_F(ClusterRunFileTest, NewerFormatVersionIsRefusedNamingBothVersions) {
    std::string bytes = readFileBytes(writeSmall());
    const std::uint32_t newer = model::io::kClusterRunFileVersion + 1;
    std::memcpy(bytes.data() + 8, &newer, sizeof newer);
    const std::string path = pathOf("newer");
    writeFileBytes(path, bytes);
    const std::optional<model::Error> error = refusalOf(path);
    ASSERT_TRUE(error);
    EXPECT_EQ(error->message(), "written by a newer Coalesce (format " + std::to_string(newer) +
                                    ", this build reads up to " +
                                    std::to_string(model::io::kClusterRunFileVersion) + ")");
    EXPECT_EQ(error->kind(), model::ErrorKind::NewerVersion);
    EXPECT_EQ(error->context().byteOffset, 8);
}

// Format 3 lacked the MFPT rate, 2 also the flow groups' positions, 1 stored more per cluster.
TEST_F(ClusterRunFileTest, EveryOlderFormatVersionIsRefusedAskingForANewAnalysis) {
    EXPECT_GT(model::io::kClusterRunFileVersion, 3u); // format 3 is among the refused
    const std::string written = readFileBytes(writeSmall());
    for (std::uint32_t older = 1; older < model::io::kClusterRunFileVersion; ++older) {
        std::string bytes = written;
        std::memcpy(bytes.data() + 8, &older, sizeof older);
        const std::string path = pathOf("older" + std::to_string(older));
        writeFileBytes(path, bytes);
        const std::optional<model::Error> error = refusalOf(path);
        ASSERT_TRUE(error) << "format " << older;
        EXPECT_EQ(error->message(), "was written by an earlier Coalesce (format " +
                                        std::to_string(older) + ", this build reads " +
                                        std::to_string(model::io::kClusterRunFileVersion) +
                                        "); compute the analysis again");
        EXPECT_NE(error->kind(), model::ErrorKind::NewerVersion); // no update of Coalesce helps
        EXPECT_EQ(error->context().byteOffset, 8);
    }
}

TEST_F(ClusterRunFileTest, ARunWhoseSpecCannotBeReadBackIsRefused) {
    const std::string path = pathOf("repeated.coalesce-run");
    writeClusterRunFile(smallRun("cutoff=1.5,cutoff=2"), kSmallStamp, path);
    const std::optional<model::Error> error = refusalOf(path);
    ASSERT_TRUE(error);
    EXPECT_EQ(error->kind(), model::ErrorKind::Duplicate);
    EXPECT_EQ(error->context().field, "header: run");
    EXPECT_NE(error->message().find("'cutoff' is given twice"), std::string::npos) << error->what();
}

TEST_F(ClusterRunFileTest, AnotherFileIsRefusedAsNotAResultsFile) {
    const std::optional<model::Error> error = refusalOf(devPath());
    ASSERT_TRUE(error);
    EXPECT_NE(error->message().find("not a Coalesce results file"), std::string::npos);
}

TEST(TrajectoryStamp, MismatchSaysWhatTheResultsWereComputedForAndWhatTheFileIsNow) {
    const TrajectoryStamp computed{"traj.dump", "/data/traj.dump", 12'345'678,
                                   1'796'119'200'000'000'000, 101};
    EXPECT_TRUE(computed.matches(computed));
    EXPECT_EQ(computed.describeMismatch(computed), "");

    TrajectoryStamp grown = computed;
    grown.bytes = 12'346'999;
    grown.modificationTimeNs = 1'796'203'805'000'000'000;
    grown.frameCount = 102;
    EXPECT_FALSE(computed.matches(grown));
    EXPECT_EQ(computed.describeMismatch(grown),
              "results were computed for traj.dump of 12,345,678 bytes modified 2026-12-01 "
              "10:00:00 UTC with 101 frames; the file is now 12,346,999 bytes modified "
              "2026-12-02 09:30:05 UTC with 102 frames");

    TrajectoryStamp other = computed;
    other.absolutePath = "/elsewhere/traj.dump";
    EXPECT_EQ(computed.describeMismatch(other),
              "results were computed for traj.dump of 12,345,678 bytes modified 2026-12-01 "
              "10:00:00 UTC with 101 frames (/data/traj.dump); the trajectory open now is "
              "/elsewhere/traj.dump of 12,345,678 bytes modified 2026-12-01 10:00:00 UTC with "
              "101 frames");
}

TEST_F(ClusterRunFileTest, StampOfFollowsTheFileOnDisk) {
    const std::string path = pathOf("traj.dump");
    writeFileBytes(path, "ITEM: TIMESTEP\n0\n");
    const TrajectoryStamp before = model::io::stampOf(path, 1);
    EXPECT_EQ(before.path, path);
    EXPECT_TRUE(std::filesystem::path(before.absolutePath).is_absolute());
    EXPECT_EQ(before.bytes, 17u);
    EXPECT_TRUE(before.matches(model::io::stampOf(path, 1)));

    std::ofstream(path, std::ios::app) << "more\n";
    const TrajectoryStamp after = model::io::stampOf(path, 1);
    EXPECT_EQ(after.bytes, 22u);
    EXPECT_NE(before.describeMismatch(after).find("; the file is now 22 bytes"), std::string::npos)
        << before.describeMismatch(after);
    EXPECT_THROW(model::io::stampOf(pathOf("missing.dump"), 1), model::Error);
}

TEST_F(ClusterRunFileTest, WritingIntoAMissingDirectoryFailsAndLeavesNoFile) {
    const std::string path = pathOf("missing/small.coalesce-run");
    try {
        writeClusterRunFile(smallRun(), kSmallStamp, path);
        FAIL() << "writing into a missing directory succeeded";
    } catch (const model::Error& e) {
        EXPECT_EQ(e.context().file, path);
    }
    EXPECT_FALSE(std::filesystem::exists(pathOf("missing")));
}

TEST_F(ClusterRunFileTest, AFailedWriteLeavesTheOldFileIntactAndNoTemporaryFile) {
    const std::string path = writeSmall();
    const std::string old = readFileBytes(path);
    // Computed first: opening the trajectory writes cache files, which the limit would stop.
    const auto& bigRun = devRun();
    // The process may not grow any file past a few kilobytes: writing the real run over the
    // small one fails part way, with EFBIG instead of SIGXFSZ.
    rlimit saved{};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
    const auto previousHandler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit small = saved;
    small.rlim_cur = old.size() + 4096;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    std::optional<model::Error> error;
    try {
        writeClusterRunFile(bigRun, kSmallStamp, path);
    } catch (const model::Error& e) {
        error = e;
    }
    ::setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, previousHandler);

    ASSERT_TRUE(error) << "the write did not fail";
    EXPECT_EQ(error->context().file, path);
    EXPECT_EQ(readFileBytes(path), old);
    expectSameRun(smallRun(), *readClusterRunFile(path).run);
    const auto entries =
        std::distance(std::filesystem::directory_iterator(dir_.path().toStdString()),
                      std::filesystem::directory_iterator());
    EXPECT_EQ(entries, 1);
}

// ---- ClusterLabelSeries' encoded frames, as the reader uses them ----

TEST(ClusterLabelSeriesEncoded, EncodedFramesCopyIntoAnEqualSeriesSharingIdSets) {
    const model::ClusterRun run = smallRun();
    const model::ClusterLabelSeries& original = run.labels();
    model::ClusterLabelSeries copy;
    for (std::size_t f = 0; f < original.frameCount(); ++f) {
        const auto encoded = original.encodedFrame(f);
        copy.appendEncoded(encoded.ids, encoded.labels, encoded.clusterCount);
    }
    ASSERT_EQ(copy.frameCount(), original.frameCount());
    for (std::size_t f = 0; f < original.frameCount(); ++f) {
        EXPECT_EQ(copy.frame(f).ids, original.frame(f).ids);
        EXPECT_EQ(copy.frame(f).labels.labels(), original.frame(f).labels.labels());
    }
    EXPECT_EQ(copy.memoryBytes(), original.memoryBytes());
}

TEST(ClusterLabelSeriesEncoded, DamagedStreamsAndIdSetsAreRefusedLeavingTheSeriesUnchanged) {
    const auto ids =
        std::make_shared<const std::vector<std::int64_t>>(std::vector<std::int64_t>{1, 2, 3});
    struct Case {
        const char* what;
        std::vector<std::uint8_t> stream;
        std::uint32_t clusterCount;
    };
    const std::vector<Case> cases{
        {"gap past the last particle", {3, 1}, 1},
        {"second pair runs past the end", {1, 1, 1, 1}, 1},
        {"label 0", {0, 0}, 1},
        {"label above the cluster count", {0, 2}, 1},
        {"stream ends inside a pair", {0}, 1},
        {"stream ends inside a varint", {0, 0x81}, 1},
        {"varint wider than 64 bits",
         {0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0x7f, 1},
         1},
        {"an empty cluster", {0, 1}, 2},
        {"more clusters than particles", {0, 1, 0, 2, 0, 3}, 4},
    };
    model::ClusterLabelSeries series;
    for (const Case& c : cases) {
        EXPECT_THROW(series.appendEncoded(ids, c.stream, c.clusterCount), model::Error) << c.what;
        EXPECT_EQ(series.frameCount(), 0u) << c.what;
    }
    const auto unsorted =
        std::make_shared<const std::vector<std::int64_t>>(std::vector<std::int64_t>{1, 3, 3});
    EXPECT_THROW(series.appendEncoded(unsorted, std::vector<std::uint8_t>{0, 1}, 1), model::Error);
    EXPECT_THROW(series.appendEncoded(nullptr, std::vector<std::uint8_t>{}, 0), model::Error);
    EXPECT_EQ(series.frameCount(), 0u);

    series.appendEncoded(ids, std::vector<std::uint8_t>{0, 1, 1, 1}, 1);
    EXPECT_EQ(series.frame(0).labels.labels(), (std::vector<std::uint32_t>{1, 0, 1}));
}

} // namespace
