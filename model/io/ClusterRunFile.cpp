#include "model/io/ClusterRunFile.h"

#include "model/data/Error.h"
#include "model/io/AtomicFileWriter.h"
#include "model/io/ByteCursor.h"
#include "model/io/RandomAccessFile.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <span>
#include <sys/stat.h>
#include <tuple>
#include <type_traits>
#include <zlib.h>

namespace coalesce::model::io {
namespace {

using nlohmann::json;

constexpr std::array<char, 8> kMagic{'C', 'O', 'A', 'L', 'R', 'U', 'N', '\0'};
constexpr std::uint64_t kFixedHeaderBytes = 28;
constexpr std::uint64_t kFixedHeaderChecked = 24; // the bytes before the header checksum
constexpr std::uint64_t kMaxJsonBytes = std::uint64_t(16) << 20;
constexpr const char* kFormatName = "Coalesce cluster run";

enum Section : std::size_t { Timesteps, Labels, Properties, Tracks, Flows, Observed };
struct SectionKind {
    std::array<char, 4> tag;
    const char* name;
};
constexpr std::array<SectionKind, 6> kSections{{{{'T', 'I', 'M', 'E'}, "timesteps"},
                                                {{'L', 'A', 'B', 'L'}, "labels"},
                                                {{'P', 'R', 'O', 'P'}, "properties"},
                                                {{'T', 'R', 'A', 'K'}, "tracks"},
                                                {{'F', 'L', 'O', 'W'}, "flow groups"},
                                                {{'O', 'B', 'S', 'V'}, "observables"}}};
constexpr std::uint64_t kTableEntryBytes = 24;
constexpr std::uint64_t kTableBytes = kSections.size() * kTableEntryBytes + 4;
constexpr std::uint64_t kRecordBytes = 4 + 17 * 8 + 1;

struct TableEntry {
    std::uint32_t crc = 0;
    std::uint64_t offset = 0;
    std::uint64_t length = 0;
};

std::uint32_t crcUpdate(std::uint32_t crc, const void* data, std::size_t bytes) {
    const auto* p = static_cast<const Bytef*>(data);
    while (bytes > 0) { // zlib takes 32-bit lengths
        const auto chunk = static_cast<uInt>(std::min<std::size_t>(bytes, std::size_t(1) << 30));
        crc = static_cast<std::uint32_t>(crc32(crc, p, chunk));
        p += chunk;
        bytes -= chunk;
    }
    return crc;
}

template <typename T> void put(char* at, T value) {
    static_assert(std::is_trivially_copyable_v<T>);
    std::memcpy(at, &value, sizeof value);
}

template <typename T> T get(const char* at) {
    T value;
    std::memcpy(&value, at, sizeof value);
    return value;
}

std::string withThousands(std::uint64_t value) {
    const std::string digits = std::to_string(value);
    std::string out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0)
            out += ',';
        out += digits[i];
    }
    return out;
}

std::string utcTime(std::int64_t nanoseconds) {
    const std::time_t seconds = static_cast<std::time_t>(nanoseconds / 1'000'000'000);
    std::tm parts{};
    gmtime_r(&seconds, &parts);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &parts);
    return text;
}

// ---- writing ---------------------------------------------------------------------------

// The FLOW section's per-track arrays, in their order in the file.
constexpr std::array kFlowCountFields{&FlowCounts::toTracks, &FlowCounts::evaporated,
                                      &FlowCounts::fromTracks, &FlowCounts::condensed};

// Appends one section after another, keeping the CRC-32 and extent of the current one.
// Values are staged in a block: zlib's crc32 costs far more per call than per byte.
class SectionWriter {
public:
    explicit SectionWriter(AtomicFileWriter& out)
        : out_(out), start_(out.size()), staged_(kBlockBytes) {}

    void bytes(const void* data, std::size_t count) {
        if (used_ + count > kBlockBytes)
            flush();
        if (count >= kBlockBytes) {
            out_.append(data, count);
            crc_ = crcUpdate(crc_, data, count);
            return;
        }
        std::memcpy(staged_.data() + used_, data, count);
        used_ += count;
    }
    // Fixed-size values: a copy the compiler inlines (millions of them per run).
    template <typename T> void value(T v) {
        if (used_ + sizeof v > kBlockBytes)
            flush();
        put(staged_.data() + used_, v);
        used_ += sizeof v;
    }
    void u8(std::uint8_t v) { value(v); }
    void u32(std::uint32_t v) { value(v); }
    void u64(std::uint64_t v) { value(v); }
    void i64(std::int64_t v) { value(v); }
    void f64(double v) { value(v); }
    template <typename T> void array(std::span<const T> values) {
        bytes(values.data(), values.size_bytes());
    }
    template <typename T> void array(const std::vector<T>& values) {
        array(std::span<const T>(values));
    }
    void text(const std::string& s) {
        u64(s.size());
        bytes(s.data(), s.size());
    }
    void vector3(const glm::dvec3& v) {
        for (int i = 0; i < 3; ++i)
            f64(v[i]);
    }
    void matrix3(const glm::dmat3& m) {
        for (int column = 0; column < 3; ++column)
            vector3(m[column]);
    }
    void trackList(std::span<const std::uint32_t> tracks) {
        u64(tracks.size());
        array(tracks);
    }

    TableEntry finish() {
        flush();
        const TableEntry entry{crc_, start_, out_.size() - start_};
        start_ = out_.size();
        crc_ = 0;
        return entry;
    }

private:
    static constexpr std::size_t kBlockBytes = 1 << 16;

    void flush() {
        out_.append(staged_.data(), used_);
        crc_ = crcUpdate(crc_, staged_.data(), used_);
        used_ = 0;
    }

    AtomicFileWriter& out_;
    std::uint64_t start_;
    std::uint32_t crc_ = 0;
    std::vector<char> staged_; // kBlockBytes, of which used_ hold values
    std::size_t used_ = 0;
};

json headerOf(const ClusterRun& run, const TrajectoryStamp& stamp) {
    const ClusterRunInfo& info = run.info();
    return {{"format", kFormatName},
            {"run",
             {{"name", info.name},
              {"kind", info.kind},
              {"parameters", info.parameters},
              {"title", info.title},
              {"molecules", info.molecules},
              {"observableParameters", info.observableParameters},
              {"trajectoryPath", info.trajectoryPath}}},
            {"trajectory",
             {{"path", stamp.path},
              {"absolutePath", stamp.absolutePath},
              {"bytes", stamp.bytes},
              {"modificationTimeNs", stamp.modificationTimeNs},
              {"frames", stamp.frameCount}}},
            {"counts",
             {{"frames", run.frameCount()},
              {"tracks", run.tracks().trackCount()},
              {"events", run.tracks().events().size()},
              {"flowGroups", run.flowGroups().groups().size()}}}};
}

void writeLabels(SectionWriter& w, const ClusterLabelSeries& labels) {
    const std::vector<std::int64_t>* previous = nullptr;
    for (std::size_t f = 0; f < labels.frameCount(); ++f) {
        const ClusterLabelSeries::EncodedFrame frame = labels.encodedFrame(f);
        const bool sameIds = previous && (previous == frame.ids.get() || *previous == *frame.ids);
        w.u8(sameIds ? 0 : 1);
        if (!sameIds) {
            w.u64(frame.ids->size());
            w.array(*frame.ids);
        }
        previous = frame.ids.get();
        w.u32(frame.clusterCount);
        w.u64(frame.labels.size());
        w.bytes(frame.labels.data(), frame.labels.size());
    }
}

void writeProperties(SectionWriter& w, const ClusterRun& run) {
    for (std::size_t f = 0; f < run.frameCount(); ++f)
        for (const ClusterRecord& record : run.properties(f).clusters()) {
            w.u32(record.size);
            w.f64(record.mass);
            w.vector3(record.centre);
            w.f64(record.radiusOfGyration);
            w.matrix3(record.ellipsoid.axes);
            w.vector3(record.ellipsoid.radii);
            w.u8(record.spanningAxes);
        }
}

void writeTracks(SectionWriter& w, const ClusterTracks& tracks) {
    for (const ClusterTrack& track : tracks.tracks()) {
        w.u64(track.firstFrame);
        w.u64(track.sizes.size());
        w.array(track.sizes);
    }
    for (std::size_t f = 0; f < tracks.frameCount(); ++f) {
        const std::span<const std::uint32_t> ofFrame = tracks.tracksOfFrame(f);
        w.bytes(ofFrame.data(), ofFrame.size_bytes());
    }
    for (const TrackEvent& event : tracks.events()) {
        w.u64(event.frame);
        w.u8(static_cast<std::uint8_t>(event.kind));
        w.trackList(event.from);
        w.trackList(event.to);
    }
}

void writeFlows(SectionWriter& w, const FlowGroups& flows, const FlowGroupPositions& positions) {
    for (std::size_t g = 0; g < flows.groupCount(); ++g) {
        const FlowGroup group = flows.group(g);
        w.u32(group.fromTrack);
        w.u64(group.fromFrame);
        w.u32(group.toTrack);
        w.u64(group.toFrame);
        w.u64(group.members.size());
        w.array(group.members);
        const FlowGroupPlace& place = positions[g];
        w.vector3(place.departure);
        w.vector3(place.arrival);
    }
    for (std::uint32_t t = 0; t < flows.trackCount(); ++t) {
        const TrackFlows track = flows.trackFlows(t);
        for (const auto field : kFlowCountFields)
            for (const FlowCounts& counts : track.frames)
                w.u32(counts.*field);
    }
}

void writeObservables(SectionWriter& w, const Observables& observables) {
    w.u64(observables.threshold());
    for (const FrameObservables& frame : observables.frames()) {
        w.i64(frame.timestep);
        w.f64(frame.time);
        w.u64(frame.sizeDistribution.size());
        for (const auto& [size, clusters] : frame.sizeDistribution) {
            w.u32(size);
            w.u32(clusters);
        }
        w.u32(frame.clustersAtThreshold);
        w.u32(frame.largestCluster);
    }
    const NucleationRate& rate = observables.nucleationRate();
    w.u8(rate.found ? 1 : 0);
    w.u64(rate.firstFrame);
    w.u64(rate.lastFrame);
    w.f64(rate.slope);
    w.f64(rate.volume);
    w.f64(rate.rate);
    w.f64(rate.rSquared);
    w.text(rate.unit);
    w.text(rate.windowRule);
    const CriticalSize& critical = observables.criticalSize();
    w.u8(critical.found ? 1 : 0);
    w.f64(critical.size);
    w.u64(critical.perSize.size());
    for (const GrowthCount& count : critical.perSize) {
        w.u32(count.size);
        w.u32(count.grew);
        w.u32(count.unchanged);
        w.u32(count.shrank);
    }
    const MfptRate& mfpt = observables.mfpt();
    w.u8(mfpt.found ? 1 : 0);
    w.u64(mfpt.passageTimes.size());
    for (const FirstPassageTime& passage : mfpt.passageTimes) {
        w.u32(passage.size);
        w.f64(passage.time);
    }
    w.u32(mfpt.firstSize);
    w.u32(mfpt.lastSize);
    for (const double value :
         {mfpt.tauJ, mfpt.c, mfpt.criticalSize, mfpt.volume, mfpt.rate, mfpt.rSquared})
        w.f64(value);
    w.text(mfpt.unit);
    w.text(mfpt.windowRule);
}

// ---- reading ---------------------------------------------------------------------------

// Reads one section held in memory. Every read is checked against the section's end and
// every value against its range; messages name the file, the absolute offset of the value
// and "section: field".
class SectionReader {
public:
    SectionReader(std::string_view bytes, std::uint64_t offset, const std::string& path,
                  const char* section)
        : cursor_(bytes, offset, path), path_(path), section_(section) {}

    std::uint64_t offset() const { return cursor_.offset(); }

    template <typename T> T read(const char* field) { return cursor_.read<T>(field); }
    bool flag(const char* field) {
        const std::uint64_t at = offset();
        const auto value = read<std::uint8_t>(field);
        if (value > 1)
            fail(at, field, "a flag must be 0 or 1", std::to_string(value));
        return value == 1;
    }
    // A count of elements of `elementBytes` each that must fit in what is left.
    std::uint64_t count(const char* field, std::uint64_t elementBytes) {
        const auto value = read<std::uint64_t>(field);
        cursor_.requireElements(value, elementBytes, name(field));
        return value;
    }
    template <typename T> std::vector<T> array(std::uint64_t count, const char* field) {
        cursor_.requireElements(count, sizeof(T), name(field));
        std::vector<T> values(count);
        cursor_.copyArray(values.data(), count, sizeof(T), name(field));
        return values;
    }
    std::string_view take(std::uint64_t count, const char* field) {
        return cursor_.take(count, name(field));
    }
    void require(std::uint64_t count, std::uint64_t elementBytes, const char* field) {
        cursor_.requireElements(count, elementBytes, name(field));
    }
    std::string text(const char* field) {
        const std::uint64_t length = count(field, 1);
        return std::string(take(length, field));
    }
    glm::dvec3 vector3(const char* field) {
        glm::dvec3 v;
        for (int i = 0; i < 3; ++i)
            v[i] = read<double>(field);
        return v;
    }
    glm::dmat3 matrix3(const char* field) {
        glm::dmat3 m;
        for (int column = 0; column < 3; ++column)
            m[column] = vector3(field);
        return m;
    }
    // A list of track IDs (below `trackCount`), sorted.
    std::vector<std::uint32_t> trackList(const char* field, std::uint64_t trackCount) {
        const std::uint64_t n = count(field, 4);
        const std::uint64_t at = offset();
        std::vector<std::uint32_t> tracks = array<std::uint32_t>(n, field);
        for (std::size_t i = 0; i < tracks.size(); ++i)
            if (tracks[i] >= trackCount || (i > 0 && tracks[i] < tracks[i - 1]))
                fail(at + 4 * i, field,
                     "track lists must be sorted IDs below the track count " +
                         std::to_string(trackCount),
                     std::to_string(tracks[i]));
        return tracks;
    }

    [[noreturn]] void fail(std::uint64_t at, const std::string& field, const std::string& message,
                           std::string value = {}) const {
        throw Error(message, ErrorContext::atByte(path_, static_cast<std::int64_t>(at), name(field),
                                                  std::move(value)));
    }
    void finish() const {
        if (cursor_.remaining() != 0)
            fail(offset(), "end",
                 std::to_string(cursor_.remaining()) +
                     " bytes are left over after the last value: the counts do not match");
    }

private:
    std::string name(std::string_view field) const {
        return std::string(section_) + ": " + std::string(field);
    }

    ByteCursor cursor_;
    const std::string& path_;
    const char* section_;
};

struct Counts {
    std::uint64_t frames = 0;
    std::uint64_t tracks = 0;
    std::uint64_t events = 0;
    std::uint64_t flowGroups = 0;
};

struct Header {
    ClusterRunInfo info;
    TrajectoryStamp stamp;
    Counts counts;
};

// Typed access to the JSON header: a missing key or a value of another type is an Error
// naming "header: object.key".
class HeaderReader {
public:
    explicit HeaderReader(const std::string& path) : path_(path) {}

    const json& object(const json& parent, const char* key) const {
        const json& value = member(parent, key);
        if (!value.is_object())
            fail(key, "an object");
        return value;
    }
    std::string text(const json& parent, const char* key) const {
        const json& value = member(parent, key);
        if (!value.is_string())
            fail(key, "a string");
        return value.get<std::string>();
    }
    bool flag(const json& parent, const char* key) const {
        const json& value = member(parent, key);
        if (!value.is_boolean())
            fail(key, "true or false");
        return value.get<bool>();
    }
    std::uint64_t count(const json& parent, const char* key) const {
        const json& value = member(parent, key);
        if (!value.is_number_unsigned())
            fail(key, "a whole number >= 0");
        return value.get<std::uint64_t>();
    }
    std::int64_t integer(const json& parent, const char* key) const {
        const json& value = member(parent, key);
        if (!value.is_number_integer() ||
            (value.is_number_unsigned() &&
             value.get<std::uint64_t>() > std::uint64_t(std::numeric_limits<std::int64_t>::max())))
            fail(key, "a whole number");
        return value.get<std::int64_t>();
    }

private:
    const json& member(const json& parent, const char* key) const {
        const auto it = parent.find(key);
        if (it == parent.end())
            throw Error(
                "the JSON header lacks this entry",
                ErrorContext::atByte(path_, kFixedHeaderBytes, std::string("header: ") + key));
        return *it;
    }
    [[noreturn]] void fail(const char* key, const char* wanted) const {
        throw Error(std::string("the JSON header entry is not ") + wanted,
                    ErrorContext::atByte(path_, kFixedHeaderBytes, std::string("header: ") + key));
    }

    const std::string& path_;
};

Header parseHeader(std::string_view text, const std::string& path) {
    json root;
    try {
        root = json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        throw Error(std::string("the JSON header is not valid JSON: ") + e.what(),
                    ErrorContext::atByte(
                        path, static_cast<std::int64_t>(kFixedHeaderBytes + e.byte - 1), "header"));
    }
    if (!root.is_object())
        throw Error("the JSON header is not an object",
                    ErrorContext::atByte(path, kFixedHeaderBytes, "header"));
    const HeaderReader h(path);
    if (h.text(root, "format") != kFormatName)
        throw Error(std::string("the JSON header does not describe a ") + kFormatName,
                    ErrorContext::atByte(path, kFixedHeaderBytes, "header: format"));
    Header header;
    const json& run = h.object(root, "run");
    header.info = {h.text(run, "name"),          h.text(run, "kind"),
                   h.text(run, "parameters"),    h.text(run, "title"),
                   h.flag(run, "molecules"),     h.text(run, "observableParameters"),
                   h.text(run, "trajectoryPath")};
    // The spec repeats the run: it must be one the analysis can read back.
    try {
        (void)header.info.spec();
    } catch (const Error& e) {
        throw Error("the JSON header's run is not a valid run spec: " + e.message(),
                    ErrorContext::atByte(path, kFixedHeaderBytes, "header: run"), e.kind());
    }
    const json& trajectory = h.object(root, "trajectory");
    header.stamp = {h.text(trajectory, "path"), h.text(trajectory, "absolutePath"),
                    h.count(trajectory, "bytes"), h.integer(trajectory, "modificationTimeNs"),
                    h.count(trajectory, "frames")};
    const json& counts = h.object(root, "counts");
    header.counts = {h.count(counts, "frames"), h.count(counts, "tracks"),
                     h.count(counts, "events"), h.count(counts, "flowGroups")};
    return header;
}

std::vector<std::int64_t> readTimesteps(SectionReader& r, const Counts& counts) {
    const std::uint64_t at = r.offset();
    std::vector<std::int64_t> timesteps = r.array<std::int64_t>(counts.frames, "timestep");
    for (std::size_t f = 1; f < timesteps.size(); ++f)
        if (timesteps[f] <= timesteps[f - 1])
            r.fail(at + 8 * f, "timestep",
                   "timesteps must increase; frame " + std::to_string(f) + " repeats or goes back",
                   std::to_string(timesteps[f]));
    return timesteps;
}

ClusterLabelSeries readLabels(SectionReader& r, const Counts& counts) {
    ClusterLabelSeries labels;
    std::shared_ptr<const std::vector<std::int64_t>> ids;
    for (std::uint64_t f = 0; f < counts.frames; ++f) {
        const std::uint64_t frameAt = r.offset();
        if (r.flag("ID set")) {
            const std::uint64_t n = r.count("particle count", 8);
            ids = std::make_shared<const std::vector<std::int64_t>>(
                r.array<std::int64_t>(n, "particle IDs"));
        } else if (!ids) {
            r.fail(frameAt, "ID set", "frame 0 refers to the particle IDs of a previous frame");
        }
        const auto clusterCount = r.read<std::uint32_t>("cluster count");
        const std::uint64_t streamBytes = r.count("stream length", 1);
        const std::string_view stream = r.take(streamBytes, "stream");
        try {
            labels.appendEncoded(
                ids, {reinterpret_cast<const std::uint8_t*>(stream.data()), stream.size()},
                clusterCount);
        } catch (const Error& e) {
            r.fail(frameAt, e.context().field, e.message(), e.context().value);
        }
    }
    return labels;
}

std::vector<ClusterProperties> readProperties(SectionReader& r, const ClusterLabelSeries& labels,
                                              const std::string& path) {
    std::vector<ClusterProperties> properties;
    properties.reserve(labels.frameCount());
    for (std::size_t f = 0; f < labels.frameCount(); ++f) {
        const std::size_t clusters = labels.clusterCount(f);
        r.require(clusters, kRecordBytes, "cluster records");
        std::vector<ClusterRecord> records(clusters);
        for (std::size_t k = 0; k < clusters; ++k) {
            ClusterRecord& record = records[k];
            record.cluster = static_cast<std::uint32_t>(k + 1);
            record.size = r.read<std::uint32_t>("size");
            record.mass = r.read<double>("mass");
            record.centre = r.vector3("centre");
            record.radiusOfGyration = r.read<double>("radius of gyration");
            record.ellipsoid.axes = r.matrix3("ellipsoid axes");
            record.ellipsoid.radii = r.vector3("ellipsoid radii");
            const std::uint64_t spanningAt = r.offset();
            record.spanningAxes = r.read<std::uint8_t>("spanning axes");
            if (record.spanningAxes > 7)
                r.fail(spanningAt, "spanning axes", "a set of the three cell axes (0 to 7)",
                       std::to_string(record.spanningAxes));
        }
        properties.emplace_back(std::move(records), path);
    }
    return properties;
}

ClusterTracks readTracks(SectionReader& r, const Counts& counts, const ClusterLabelSeries& labels) {
    // Each track takes at least 20 bytes: this bounds the reservation by the section's size.
    r.require(counts.tracks, 20, "tracks");
    std::vector<std::size_t> firstFrames(counts.tracks);
    JaggedArray<std::uint32_t> sizes;
    for (std::size_t& firstFrame : firstFrames) {
        const std::uint64_t at = r.offset();
        firstFrame = r.read<std::uint64_t>("first frame");
        const std::uint64_t length = r.count("track length", 4);
        if (length == 0 || firstFrame >= counts.frames || length > counts.frames - firstFrame)
            r.fail(at, "track span",
                   "a track must span 1 or more of the run's " + std::to_string(counts.frames) +
                       " frames",
                   std::to_string(firstFrame) + "+" + std::to_string(length));
        sizes.pushBack(r.array<std::uint32_t>(length, "track sizes"));
    }
    std::vector<std::vector<std::uint32_t>> trackOfCluster(labels.frameCount());
    for (std::size_t f = 0; f < labels.frameCount(); ++f) {
        const std::uint64_t at = r.offset();
        trackOfCluster[f] = r.array<std::uint32_t>(labels.clusterCount(f), "track of cluster");
        for (std::size_t k = 0; k < trackOfCluster[f].size(); ++k) {
            const std::uint32_t t = trackOfCluster[f][k];
            if (t >= firstFrames.size() || !ClusterTrack{firstFrames[t], sizes[t]}.existsAt(f))
                r.fail(at + 4 * k, "track of cluster",
                       "cluster " + std::to_string(k + 1) + " of frame " + std::to_string(f) +
                           " names a track that does not exist at that frame",
                       std::to_string(t));
        }
    }
    // Each event takes at least 25 bytes.
    r.require(counts.events, 25, "events");
    TrackEventList events;
    for (std::uint64_t e = 0; e < counts.events; ++e) {
        const std::uint64_t at = r.offset();
        const auto frame = r.read<std::uint64_t>("event frame");
        if (frame >= counts.frames)
            r.fail(at, "event frame", "an event must lie within the run's frames",
                   std::to_string(frame));
        const auto kind = r.read<std::uint8_t>("event kind");
        if (kind > static_cast<std::uint8_t>(TrackEventKind::Split))
            r.fail(at + 8, "event kind", "unknown track event kind", std::to_string(kind));
        const std::vector<std::uint32_t> from = r.trackList("event from", firstFrames.size());
        const std::vector<std::uint32_t> to = r.trackList("event to", firstFrames.size());
        events.add(frame, static_cast<TrackEventKind>(kind), from, to);
    }
    return ClusterTracks(std::move(trackOfCluster), std::move(firstFrames), std::move(sizes),
                         std::move(events));
}

struct StoredFlows {
    FlowGroups groups;
    FlowGroupPositions positions;
};

StoredFlows readFlows(SectionReader& r, const Counts& counts, const ClusterTracks& tracks) {
    r.require(counts.flowGroups, 80, "groups"); // each takes at least 80 bytes
    FlowGroupList groups;
    HugePageVector<FlowGroupPlace> places;
    places.reserve(counts.flowGroups);
    for (std::uint64_t g = 0; g < counts.flowGroups; ++g) {
        const std::uint64_t at = r.offset();
        const auto fromTrack = r.read<std::uint32_t>("from track");
        const auto fromFrame = r.read<std::uint64_t>("from frame");
        const auto toTrack = r.read<std::uint32_t>("to track");
        const auto toFrame = r.read<std::uint64_t>("to frame");
        const auto exists = [&](std::uint32_t track, std::size_t frame) {
            return track < tracks.trackCount() && tracks.track(track).existsAt(frame);
        };
        if (fromFrame >= toFrame || !exists(fromTrack, fromFrame) || !exists(toTrack, toFrame))
            r.fail(at, "group",
                   "a flow group must go forward in time between tracks that exist then",
                   std::to_string(fromTrack) + "@" + std::to_string(fromFrame) + " -> " +
                       std::to_string(toTrack) + "@" + std::to_string(toFrame));
        if (g > 0) {
            const FlowGroup previous = groups[g - 1];
            if (std::tie(previous.fromTrack, previous.fromFrame, previous.toTrack,
                         previous.toFrame) >= std::tie(fromTrack, fromFrame, toTrack, toFrame))
                r.fail(at, "group", "flow groups must be sorted by (from, to) without repeats");
        }
        const std::uint64_t n = r.count("member count", 8);
        const std::uint64_t membersAt = r.offset();
        const std::vector<std::int64_t> members = r.array<std::int64_t>(n, "members");
        const auto repeat =
            std::adjacent_find(members.begin(), members.end(), std::greater_equal<>());
        if (repeat != members.end())
            r.fail(membersAt + 8 * std::uint64_t(repeat - members.begin() + 1), "members",
                   "members must be strictly ascending particle IDs");
        groups.add(fromTrack, fromFrame, toTrack, toFrame, members);
        FlowGroupPlace place;
        place.departure = r.vector3("mean departure");
        place.arrival = r.vector3("mean arrival");
        places.push_back(place);
    }
    std::vector<std::size_t> firstFrames;
    JaggedArray<FlowCounts> flowCounts;
    for (const ClusterTrack& track : tracks.tracks()) {
        firstFrames.push_back(track.firstFrame);
        flowCounts.pushBack(track.sizes.size(), {});
        const std::span<FlowCounts> frames = flowCounts.mutableRow(flowCounts.size() - 1);
        for (const auto field : kFlowCountFields) {
            const std::vector<std::uint32_t> values =
                r.array<std::uint32_t>(frames.size(), "track flow counts");
            for (std::size_t k = 0; k < frames.size(); ++k)
                frames[k].*field = values[k];
        }
    }
    return {FlowGroups(std::move(groups), std::move(firstFrames), std::move(flowCounts)),
            FlowGroupPositions(std::move(places))};
}

MfptRate readMfpt(SectionReader& r) {
    MfptRate mfpt;
    mfpt.found = r.flag("mfpt found");
    mfpt.passageTimes.resize(r.count("passage time count", 12));
    for (std::size_t i = 0; i < mfpt.passageTimes.size(); ++i) {
        const std::uint64_t at = r.offset();
        FirstPassageTime& passage = mfpt.passageTimes[i];
        passage.size = r.read<std::uint32_t>("passage size");
        passage.time = r.read<double>("passage time");
        if (passage.size != i + 1)
            r.fail(at, "passage size", "sizes must run 1, 2, 3, ...", std::to_string(passage.size));
        if (i > 0 && !(passage.time >= mfpt.passageTimes[i - 1].time))
            r.fail(at + 4, "passage time", "first passage times must not decrease with the size");
    }
    const std::uint64_t windowAt = r.offset();
    mfpt.firstSize = r.read<std::uint32_t>("mfpt first size");
    mfpt.lastSize = r.read<std::uint32_t>("mfpt last size");
    if (mfpt.found && (mfpt.firstSize < 1 || mfpt.firstSize > mfpt.lastSize ||
                       mfpt.lastSize > mfpt.passageTimes.size()))
        r.fail(windowAt, "mfpt window", "the fit window must lie within the sizes reached",
               std::to_string(mfpt.firstSize) + ".." + std::to_string(mfpt.lastSize));
    for (double* value :
         {&mfpt.tauJ, &mfpt.c, &mfpt.criticalSize, &mfpt.volume, &mfpt.rate, &mfpt.rSquared})
        *value = r.read<double>("mfpt fit");
    mfpt.unit = r.text("mfpt unit");
    mfpt.windowRule = r.text("mfpt window rule");
    return mfpt;
}

Observables readObservables(SectionReader& r, const std::vector<std::int64_t>& timesteps) {
    const auto threshold = r.read<std::uint64_t>("threshold");
    r.require(timesteps.size(), 32, "frames"); // each takes at least 32 bytes
    std::vector<FrameObservables> frames(timesteps.size());
    for (std::size_t f = 0; f < frames.size(); ++f) {
        FrameObservables& frame = frames[f];
        const std::uint64_t at = r.offset();
        frame.timestep = r.read<std::int64_t>("timestep");
        if (frame.timestep != timesteps[f])
            r.fail(at, "timestep",
                   "frame " + std::to_string(f) + " disagrees with the run's timestep " +
                       std::to_string(timesteps[f]),
                   std::to_string(frame.timestep));
        frame.time = r.read<double>("time");
        const std::uint64_t sizes = r.count("size distribution length", 8);
        frame.sizeDistribution.resize(sizes);
        for (std::size_t i = 0; i < sizes; ++i) {
            const std::uint64_t entryAt = r.offset();
            frame.sizeDistribution[i] = {r.read<std::uint32_t>("size distribution"),
                                         r.read<std::uint32_t>("size distribution")};
            if (i > 0 && frame.sizeDistribution[i].first <= frame.sizeDistribution[i - 1].first)
                r.fail(entryAt, "size distribution", "sizes must be ascending",
                       std::to_string(frame.sizeDistribution[i].first));
        }
        frame.clustersAtThreshold = r.read<std::uint32_t>("clusters at threshold");
        frame.largestCluster = r.read<std::uint32_t>("largest cluster");
    }
    NucleationRate rate;
    const std::uint64_t rateAt = r.offset();
    rate.found = r.flag("rate found");
    rate.firstFrame = r.read<std::uint64_t>("rate first frame");
    rate.lastFrame = r.read<std::uint64_t>("rate last frame");
    if (rate.found && (rate.firstFrame > rate.lastFrame || rate.lastFrame >= timesteps.size()))
        r.fail(rateAt, "rate window", "the fit window must lie within the run's frames",
               std::to_string(rate.firstFrame) + ".." + std::to_string(rate.lastFrame));
    rate.slope = r.read<double>("rate slope");
    rate.volume = r.read<double>("rate volume");
    rate.rate = r.read<double>("rate");
    rate.rSquared = r.read<double>("rate r squared");
    rate.unit = r.text("rate unit");
    rate.windowRule = r.text("rate window rule");
    CriticalSize critical;
    critical.found = r.flag("critical size found");
    critical.size = r.read<double>("critical size");
    critical.perSize.resize(r.count("growth count length", 16));
    for (std::size_t i = 0; i < critical.perSize.size(); ++i) {
        const std::uint64_t at = r.offset();
        GrowthCount& count = critical.perSize[i];
        count.size = r.read<std::uint32_t>("growth count size");
        count.grew = r.read<std::uint32_t>("growth count grew");
        count.unchanged = r.read<std::uint32_t>("growth count unchanged");
        count.shrank = r.read<std::uint32_t>("growth count shrank");
        if (i > 0 && count.size <= critical.perSize[i - 1].size)
            r.fail(at, "growth count size", "sizes must be ascending", std::to_string(count.size));
    }
    MfptRate mfpt = readMfpt(r);
    return Observables(threshold, std::move(frames), std::move(rate), std::move(critical),
                       std::move(mfpt));
}

} // namespace

std::string TrajectoryStamp::describeMismatch(const TrajectoryStamp& current) const {
    if (absolutePath == current.absolutePath && bytes == current.bytes &&
        modificationTimeNs == current.modificationTimeNs && frameCount == current.frameCount)
        return {};
    const auto state = [](const TrajectoryStamp& s) {
        return withThousands(s.bytes) + " bytes modified " + utcTime(s.modificationTimeNs) +
               " with " + withThousands(s.frameCount) + " frames";
    };
    const std::string computedFor = "results were computed for " + path + " of " + state(*this);
    if (absolutePath != current.absolutePath)
        return computedFor + " (" + absolutePath + "); the trajectory open now is " +
               current.absolutePath + " of " + state(current);
    return computedFor + "; the file is now " + state(current);
}

TrajectoryStamp stampOf(const std::string& path, std::size_t frameCount) {
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0)
        throw Error(std::string("cannot inspect the trajectory: ") + std::strerror(errno),
                    ErrorContext::inFile(path));
    std::error_code error;
    std::filesystem::path absolute = std::filesystem::weakly_canonical(path, error);
    if (error)
        throw Error("cannot resolve the trajectory's absolute path: " + error.message(),
                    ErrorContext::inFile(path));
    return {path, absolute.string(), static_cast<std::uint64_t>(info.st_size),
            static_cast<std::int64_t>(info.st_mtim.tv_sec) * 1'000'000'000 + info.st_mtim.tv_nsec,
            frameCount};
}

void writeClusterRunFile(const ClusterRun& run, const TrajectoryStamp& stamp,
                         const std::string& path) {
    // Replacing bytes that are not UTF-8 (possible in Linux paths) can only make the stamp
    // mismatch later, which means a recomputation, never trusting a wrong file.
    const std::string header =
        headerOf(run, stamp).dump(-1, ' ', false, json::error_handler_t::replace);
    if (header.size() > kMaxJsonBytes)
        throw Error("the run's description is too long to store (" + withThousands(header.size()) +
                        " bytes of JSON)",
                    ErrorContext::inFile(path, "header"));
    AtomicFileWriter out(path);
    std::array<char, kFixedHeaderBytes> fixed{};
    std::memcpy(fixed.data(), kMagic.data(), kMagic.size());
    put<std::uint32_t>(fixed.data() + 8, kClusterRunFileVersion);
    put<std::uint32_t>(fixed.data() + 12, static_cast<std::uint32_t>(header.size()));
    out.append(fixed.data(), fixed.size()); // length and checksum are filled in at the end
    out.append(header.data(), header.size());

    SectionWriter w(out);
    std::array<TableEntry, kSections.size()> table;
    for (std::size_t t = 0; t < run.frameCount(); ++t)
        w.i64(run.timesteps()[t]);
    table[Timesteps] = w.finish();
    writeLabels(w, run.labels());
    table[Labels] = w.finish();
    writeProperties(w, run);
    table[Properties] = w.finish();
    writeTracks(w, run.tracks());
    table[Tracks] = w.finish();
    writeFlows(w, run.flowGroups(), run.flowGroupPositions());
    table[Flows] = w.finish();
    writeObservables(w, run.observables());
    table[Observed] = w.finish();

    std::array<char, kTableBytes> tableBytes{};
    for (std::size_t s = 0; s < kSections.size(); ++s) {
        char* entry = tableBytes.data() + s * kTableEntryBytes;
        std::memcpy(entry, kSections[s].tag.data(), 4);
        put<std::uint32_t>(entry + 4, table[s].crc);
        put<std::uint64_t>(entry + 8, table[s].offset);
        put<std::uint64_t>(entry + 16, table[s].length);
    }
    put<std::uint32_t>(tableBytes.data() + kTableBytes - 4,
                       crcUpdate(0, tableBytes.data(), kTableBytes - 4));
    out.append(tableBytes.data(), tableBytes.size());

    put<std::uint64_t>(fixed.data() + 16, out.size());
    const std::uint32_t headerCrc =
        crcUpdate(crcUpdate(0, fixed.data(), kFixedHeaderChecked), header.data(), header.size());
    put<std::uint32_t>(fixed.data() + 24, headerCrc);
    out.overwrite(0, fixed.data(), fixed.size());
    out.commit();
}

ClusterRunFileContents readClusterRunFile(const std::string& path) {
    const RandomAccessFile file(path);
    const std::uint64_t size = file.size();
    std::string fixed;
    file.read(0, std::min(size, kFixedHeaderBytes), fixed);
    if (fixed.size() < kMagic.size() || std::memcmp(fixed.data(), kMagic.data(), kMagic.size()))
        throw Error("is not a Coalesce results file (it does not start with COALRUN)",
                    ErrorContext::atByte(path, 0, "magic"));
    ByteCursor cursor(fixed, 0, path);
    cursor.skip(kMagic.size(), "magic");
    const auto version = cursor.read<std::uint32_t>("version");
    if (version > kClusterRunFileVersion)
        throw Error("written by a newer Coalesce (format " + std::to_string(version) +
                        ", this build reads up to " + std::to_string(kClusterRunFileVersion) + ")",
                    ErrorContext::atByte(path, 8, "version", std::to_string(version)),
                    ErrorKind::NewerVersion);
    if (version != kClusterRunFileVersion)
        throw Error("was written by an earlier Coalesce (format " + std::to_string(version) +
                        ", this build reads " + std::to_string(kClusterRunFileVersion) +
                        "); compute the analysis again",
                    ErrorContext::atByte(path, 8, "version", std::to_string(version)));
    const auto jsonBytes = cursor.read<std::uint32_t>("JSON header length");
    const auto recordedSize = cursor.read<std::uint64_t>("file length");
    const auto headerCrc = cursor.read<std::uint32_t>("header checksum");
    if (recordedSize != size)
        throw Error("the file is " + withThousands(size) + " bytes long but was written with " +
                        withThousands(recordedSize) + " (truncated, extended or damaged)",
                    ErrorContext::atByte(path, 16, "file length", std::to_string(recordedSize)));
    if (jsonBytes > kMaxJsonBytes || kFixedHeaderBytes + jsonBytes + kTableBytes > size)
        throw Error(
            "the JSON header length does not fit in the file",
            ErrorContext::atByte(path, 12, "JSON header length", std::to_string(jsonBytes)));
    std::string headerText;
    file.read(kFixedHeaderBytes, jsonBytes, headerText);
    if (crcUpdate(crcUpdate(0, fixed.data(), kFixedHeaderChecked), headerText.data(),
                  headerText.size()) != headerCrc)
        throw Error("the header, bytes 0 to " + std::to_string(kFixedHeaderBytes + jsonBytes - 1) +
                        ", is damaged (checksum mismatch)",
                    ErrorContext::atByte(path, 24, "header checksum"));
    const Header header = parseHeader(headerText, path);

    const std::uint64_t tableAt = size - kTableBytes;
    std::string table;
    file.read(tableAt, kTableBytes, table);
    if (crcUpdate(0, table.data(), kTableBytes - 4) !=
        get<std::uint32_t>(table.data() + kTableBytes - 4))
        throw Error("the section table is damaged (checksum mismatch)",
                    ErrorContext::atByte(path, static_cast<std::int64_t>(size - 4),
                                         "section table checksum"));
    std::array<TableEntry, kSections.size()> entries;
    std::uint64_t expectedOffset = kFixedHeaderBytes + jsonBytes;
    for (std::size_t s = 0; s < kSections.size(); ++s) {
        const char* entry = table.data() + s * kTableEntryBytes;
        const std::int64_t entryAt = static_cast<std::int64_t>(tableAt + s * kTableEntryBytes);
        const std::string field = std::string("section table: ") + kSections[s].name;
        if (std::memcmp(entry, kSections[s].tag.data(), 4) != 0)
            throw Error("unexpected section tag",
                        ErrorContext::atByte(path, entryAt, field, std::string(entry, 4)));
        entries[s] = {get<std::uint32_t>(entry + 4), get<std::uint64_t>(entry + 8),
                      get<std::uint64_t>(entry + 16)};
        if (entries[s].offset != expectedOffset || entries[s].length > tableAt - expectedOffset)
            throw Error("the section does not lie where the previous one ends, within the file",
                        ErrorContext::atByte(path, entryAt, field));
        expectedOffset += entries[s].length;
    }
    if (expectedOffset != tableAt)
        throw Error(
            "the sections do not end where the section table begins",
            ErrorContext::atByte(path, static_cast<std::int64_t>(expectedOffset), "sections"));

    std::string bytes;
    const auto section = [&](Section s) {
        file.read(entries[s].offset, entries[s].length, bytes);
        if (crcUpdate(0, bytes.data(), bytes.size()) != entries[s].crc)
            throw Error("the section, bytes " + std::to_string(entries[s].offset) + " to " +
                            std::to_string(entries[s].offset + entries[s].length - 1) +
                            ", is damaged (checksum mismatch)",
                        ErrorContext::atByte(path, static_cast<std::int64_t>(entries[s].offset),
                                             kSections[s].name));
        return SectionReader(bytes, entries[s].offset, path, kSections[s].name);
    };
    const Counts& counts = header.counts;
    SectionReader timestepReader = section(Timesteps);
    std::vector<std::int64_t> timesteps = readTimesteps(timestepReader, counts);
    timestepReader.finish();
    SectionReader labelReader = section(Labels);
    ClusterLabelSeries labels = readLabels(labelReader, counts);
    labelReader.finish();
    SectionReader propertyReader = section(Properties);
    std::vector<ClusterProperties> properties = readProperties(propertyReader, labels, path);
    propertyReader.finish();
    SectionReader trackReader = section(Tracks);
    ClusterTracks tracks = readTracks(trackReader, counts, labels);
    trackReader.finish();
    SectionReader flowReader = section(Flows);
    StoredFlows flows = readFlows(flowReader, counts, tracks);
    flowReader.finish();
    SectionReader observableReader = section(Observed);
    Observables observables = readObservables(observableReader, timesteps);
    observableReader.finish();

    try {
        return {std::make_shared<const ClusterRun>(
                    header.info, std::move(timesteps), std::move(labels), std::move(properties),
                    std::move(tracks), std::move(flows.groups), std::move(flows.positions),
                    std::move(observables)),
                header.stamp};
    } catch (const Error& e) {
        throw Error("the stored run is inconsistent: " + e.message(),
                    ErrorContext::atByte(path, static_cast<std::int64_t>(entries[Timesteps].offset),
                                         e.context().field, e.context().value));
    }
}

} // namespace coalesce::model::io
