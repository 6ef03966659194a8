#include "model/io/MmpldFormat.h"

#include "model/data/HugePages.h"
#include "model/io/ByteCursor.h"

#include <array>
#include <cmath>
#include <cstring>
#include <limits>

namespace coalesce::model::io {
namespace {

constexpr std::array<char, 6> kMagic{'M', 'M', 'P', 'L', 'D', '\0'};
constexpr std::uint64_t kHeaderBytes = 60;
// The smallest list header: two type bytes and the particle count.
constexpr std::uint64_t kMinListBytes = 10;
// Integers up to 2^24 are exact in a float: larger timestamps may have been rounded.
constexpr float kLargestExactTimestamp = 16777216.0f;

// The optional parts a frame may have; which ones it has is found by trying.
struct Layout {
    bool timestamp;
    bool listBoxes;
    bool clusterInfo;
    const char* name;
};
constexpr std::array<Layout, 5> kLayouts{{
    {true, true, false, "1.3"},
    {false, true, false, "1.3 without timestamp"},
    {true, false, false, "1.2"},
    {false, false, false, "1.0 (or 1.2 without timestamp)"},
    {false, false, true, "1.1"},
}};

bool belongsTo(const Layout& layout, std::uint16_t version) {
    switch (version) {
    case 100:
        return !layout.timestamp && !layout.listBoxes && !layout.clusterInfo;
    case 101:
        return layout.clusterInfo;
    case 102:
        return !layout.listBoxes && !layout.clusterInfo;
    default:
        return layout.listBoxes;
    }
}

std::uint64_t vertexBytes(std::uint8_t type) {
    constexpr std::array<std::uint64_t, 5> bytes{0, 12, 16, 6, 24};
    return bytes[type];
}
std::uint64_t colourBytes(std::uint8_t type) {
    constexpr std::array<std::uint64_t, 8> bytes{0, 3, 4, 4, 12, 16, 8, 8};
    return bytes[type];
}
bool isIntensity(std::uint8_t colourType) {
    return colourType == 3 || colourType == 7;
}

struct List {
    std::uint8_t vertexType = 0;
    std::uint8_t colourType = 0;
    float globalRadius = 0.0f;
    std::array<std::uint8_t, 4> globalColour{};
    std::uint64_t count = 0;
    std::uint64_t dataOffset = 0; // from the frame start
    bool hasPositions() const { return vertexType != 0; }
    std::uint64_t stride() const { return vertexBytes(vertexType) + colourBytes(colourType); }
};

struct FrameLayout {
    const Layout* layout = nullptr;
    float timestamp = 0.0f;
    std::vector<List> lists;

    std::uint64_t particleCount() const {
        std::uint64_t total = 0;
        for (const List& list : lists)
            if (list.hasPositions())
                total += list.count;
        return total;
    }
    std::optional<std::int64_t> timestep() const {
        if (!layout->timestamp || !std::isfinite(timestamp) ||
            std::abs(timestamp) > kLargestExactTimestamp || std::floor(timestamp) != timestamp)
            return std::nullopt;
        return static_cast<std::int64_t>(timestamp);
    }
};

// Reads the frame's list headers as `layout` says they are; throws Error where the
// bytes do not fit. `fetch(position, maxBytes)` returns up to maxBytes bytes of the
// frame from `position` (fewer at its end): all of them when parsing, small reads
// from the file when indexing.
template <typename Fetch>
FrameLayout walk(Fetch& fetch, std::uint64_t frameOffset, std::uint64_t frameLength,
                 const Layout& layout, const std::string& file) {
    FrameLayout out;
    out.layout = &layout;
    ByteCursor start(fetch(0, 8), frameOffset, file);
    if (layout.timestamp)
        out.timestamp = start.read<float>("timestamp");
    const auto listCount = start.read<std::uint32_t>("list count");
    std::uint64_t position = start.position();
    if (listCount > (frameLength - position) / kMinListBytes)
        throw Error("announces " + std::to_string(listCount) + " particle lists, more than the " +
                        std::to_string(frameLength) + "-byte frame can hold",
                    ErrorContext::atByte(
                        file, static_cast<std::int64_t>(frameOffset + position - 4), "list count"));
    out.lists.resize(listCount);
    for (List& list : out.lists) {
        // 64 bytes hold the longest list header (50 bytes).
        ByteCursor header(fetch(position, 64), frameOffset + position, file);
        list.vertexType = header.read<std::uint8_t>("vertex type");
        if (list.vertexType > 4)
            throw Error("is not 0–4", ErrorContext::atByte(
                                          file, static_cast<std::int64_t>(frameOffset + position),
                                          "vertex type", std::to_string(list.vertexType)));
        list.colourType = header.read<std::uint8_t>("colour type");
        if (list.colourType > 7)
            throw Error("is not 0–7",
                        ErrorContext::atByte(file,
                                             static_cast<std::int64_t>(frameOffset + position + 1),
                                             "colour type", std::to_string(list.colourType)));
        if (list.vertexType == 1 || list.vertexType == 3 || list.vertexType == 4)
            list.globalRadius = header.read<float>("global radius");
        if (list.colourType == 0)
            for (std::uint8_t& channel : list.globalColour)
                channel = header.read<std::uint8_t>("global colour");
        if (isIntensity(list.colourType))
            header.skip(8, "intensity range"); // only meaningful for a transfer function
        list.count = header.read<std::uint64_t>("particle count");
        if (layout.listBoxes)
            header.skip(24, "list bounding box");
        position += header.position();
        const std::uint64_t stride = list.stride();
        if (stride != 0 && list.count > (frameLength - position) / stride)
            throw Error(
                "needs " + std::to_string(list.count) + " × " + std::to_string(stride) +
                    " bytes but the frame has " + std::to_string(frameLength - position) + " left",
                ErrorContext::atByte(file, static_cast<std::int64_t>(frameOffset + position),
                                     "particle count", std::to_string(list.count)));
        list.dataOffset = position;
        position += list.count * stride;
        if (layout.clusterInfo) {
            ByteCursor clusters(fetch(position, 12), frameOffset + position, file);
            clusters.skip(4, "cluster count");
            const auto blobBytes = clusters.read<std::uint64_t>("cluster data size");
            position += clusters.position();
            if (blobBytes > frameLength - position)
                throw Error("is larger than the rest of the frame",
                            clusters.here("cluster data size", std::to_string(blobBytes)));
            position += blobBytes;
        }
    }
    if (position != frameLength)
        throw Error("the particle lists end " + std::to_string(frameLength - position) +
                        " bytes before the frame does",
                    ErrorContext::atByte(file, static_cast<std::int64_t>(frameOffset + position),
                                         "list count"));
    return out;
}

// The first layout whose lists account for exactly the frame's bytes. When none does,
// the error names what failed for the layout of `version` (1.3 when unknown).
template <typename Fetch>
FrameLayout detectLayout(Fetch& fetch, std::uint64_t frameOffset, std::uint64_t frameLength,
                         std::uint16_t version, const std::string& file) {
    struct Failure {
        Error error;
        const Layout* layout;
    };
    std::optional<Failure> explanation;
    for (const Layout& layout : kLayouts) {
        try {
            return walk(fetch, frameOffset, frameLength, layout, file);
        } catch (const Error& error) {
            if (!explanation ||
                (belongsTo(layout, version) && !belongsTo(*explanation->layout, version)))
                explanation = Failure{error, &layout};
        }
    }
    throw Error("no MMPLD 1.0–1.3 frame layout accounts for the frame's " +
                    std::to_string(frameLength) + " bytes; read as version " +
                    explanation->layout->name + ": " + explanation->error.message(),
                explanation->error.context());
}

// The value at `p` (unaligned, little-endian), and `p` moved past it.
template <typename T> T loadAndAdvance(const char*& p) {
    T value;
    std::memcpy(&value, p, sizeof(T));
    p += sizeof(T);
    return value;
}

// Byte channels as 0..1 by table, so that the per-particle loop has no division (the
// values are those of value / 255.0f, bit for bit: constant evaluation rounds as IEEE does).
constexpr std::array<float, 256> kByteChannel = [] {
    std::array<float, 256> table{};
    for (int i = 0; i < 256; ++i)
        table[i] = static_cast<float>(i) / 255.0f;
    return table;
}();

float unitChannel(std::uint8_t value) {
    return kByteChannel[value];
}
float unitChannel(std::uint16_t value) {
    return static_cast<float>(value) / 65535.0f;
}

} // namespace

bool MmpldFormat::recognises(std::string_view, std::string_view head) const {
    return head.size() >= kMagic.size() &&
           std::memcmp(head.data(), kMagic.data(), kMagic.size()) == 0;
}

void MmpldFormat::index(const RandomAccessFile& file, const std::string& displayName,
                        FrameIndex& index, ProgressToken& progress) const {
    progress.throwIfCancelled();
    const std::uint64_t fileSize = file.size();
    progress.setTotal(fileSize);
    if (fileSize == 0)
        throw Error("is empty", ErrorContext::atByte(displayName, 0));
    std::string header(kHeaderBytes, '\0');
    const std::uint64_t got = file.readSome(0, kHeaderBytes, header.data());
    if (got < kMagic.size() || std::memcmp(header.data(), kMagic.data(), kMagic.size()) != 0)
        throw Error("is not an MMPLD file (no MMPLD magic number)",
                    ErrorContext::atByte(displayName, 0, "magic"));
    if (got < kHeaderBytes)
        throw Error("the file is " + std::to_string(fileSize) + " bytes, shorter than the " +
                        std::to_string(kHeaderBytes) + "-byte MMPLD header (truncated)",
                    ErrorContext::atByte(displayName, 0, "header"));
    ByteCursor cursor(header, 0, displayName);
    cursor.skip(kMagic.size(), "magic");
    const auto version = cursor.read<std::uint16_t>("version");
    if (version == 0)
        throw Error("is 0: MegaMol writes 0 first and the real version when the file is "
                    "complete, so this is an interrupted write and its contents are incomplete",
                    ErrorContext::atByte(displayName, 6, "version", "0"));
    if (version < 100 || version > 103)
        throw Error("is not an MMPLD version Coalesce reads (100–103)",
                    ErrorContext::atByte(displayName, 6, "version", std::to_string(version)));
    const auto frameCount = cursor.read<std::uint32_t>("frame count");
    if (frameCount == 0)
        throw Error("is 0: the file has no frames",
                    ErrorContext::atByte(displayName, 8, "frame count", "0"));
    const std::uint64_t tableEnd = kHeaderBytes + (std::uint64_t(frameCount) + 1) * 8;
    if (tableEnd > fileSize)
        throw Error(
            "the seek table of " + std::to_string(frameCount) + " frames ends at byte " +
                std::to_string(tableEnd) + " but the file has " + std::to_string(fileSize) +
                " bytes (truncated or corrupt)",
            ErrorContext::atByte(displayName, 8, "frame count", std::to_string(frameCount)));
    std::string table;
    file.read(kHeaderBytes, tableEnd - kHeaderBytes, table);
    std::vector<std::uint64_t> offsets(std::uint64_t(frameCount) + 1);
    std::memcpy(offsets.data(), table.data(), table.size());

    index.trailingProblem.reset();
    std::string window;
    for (std::uint32_t i = 0; i < frameCount; ++i) {
        progress.throwIfCancelled();
        const std::uint64_t begin = offsets[i], end = offsets[i + 1];
        const auto where = ErrorContext::atByte(
            displayName, static_cast<std::int64_t>(kHeaderBytes + 8 * std::uint64_t(i)),
            "seek table", "frame " + std::to_string(i));
        if (begin < tableEnd || end <= begin)
            throw Error("frame " + std::to_string(i) + " has an impossible place (bytes " +
                            std::to_string(begin) + " to " + std::to_string(end) +
                            "): corrupt seek table",
                        where);
        if (end > fileSize) {
            index.trailingProblem =
                Error("the file ends here but frame " + std::to_string(i) + " ends at byte " +
                          std::to_string(end) + " (truncated): " + std::to_string(frameCount - i) +
                          " of " + std::to_string(frameCount) + " frames are left out",
                      ErrorContext::atByte(displayName, static_cast<std::int64_t>(fileSize)))
                    .what();
            break;
        }
        if (begin >= index.indexedBytes) {
            const std::uint64_t length = end - begin;
            auto fetch = [&](std::uint64_t position, std::uint64_t maxBytes) {
                window.resize(std::min(maxBytes, length - position));
                file.read(begin + position, window.size(), window);
                return std::string_view(window);
            };
            const FrameLayout layout = detectLayout(fetch, begin, length, version, displayName);
            if (!belongsTo(*layout.layout, version))
                throw Error("has the layout of MMPLD " + std::string(layout.layout->name) +
                                " but the file says version " + std::to_string(version),
                            ErrorContext::atByte(displayName, static_cast<std::int64_t>(begin),
                                                 "frame " + std::to_string(i)));
            FrameIndexEntry entry;
            entry.offset = begin;
            entry.length = length;
            entry.timestep = layout.timestep().value_or(i);
            entry.particleCount = layout.particleCount();
            index.frames.push_back(entry);
            index.indexedBytes = end;
        }
        progress.setDone(end);
    }
    if (!index.trailingProblem && offsets.back() < fileSize)
        index.trailingProblem =
            Error(std::to_string(fileSize - offsets.back()) +
                      " bytes after the last frame were ignored",
                  ErrorContext::atByte(displayName, static_cast<std::int64_t>(offsets.back())))
                .what();
    progress.setDone(fileSize);
}

ParticleFrame MmpldFormat::parse(std::string_view bytes, const FrameIndexEntry& entry,
                                 const std::string& displayName) const {
    auto fetch = [&](std::uint64_t position, std::uint64_t maxBytes) {
        return bytes.substr(position, maxBytes);
    };
    const FrameLayout layout = detectLayout(fetch, entry.offset, bytes.size(), 103, displayName);

    ParticleFrame frame;
    frame.timestep = layout.timestep().value_or(entry.timestep);
    const std::uint64_t total = layout.particleCount();
    bool anyIntensity = false, anyColour = false;
    for (const List& list : layout.lists) {
        frame.typeNames.push_back(std::to_string(frame.typeNames.size() + 1));
        if (list.hasPositions()) {
            anyIntensity |= isIntensity(list.colourType);
            anyColour |= !isIntensity(list.colourType);
        }
    }

    constexpr float kNone = std::numeric_limits<float>::quiet_NaN();
    resizeWithHugePages(frame.ids, total);
    resizeWithHugePages(frame.positions, total);
    resizeWithHugePages(frame.typeIndices, total);
    std::vector<float> radius, intensity;
    std::array<std::vector<float>, 4> colour;
    resizeWithHugePages(radius, total);
    if (anyIntensity)
        resizeWithHugePages(intensity, total);
    if (anyColour)
        for (auto& channel : colour)
            resizeWithHugePages(channel, total);

    // The bounds are checked once per list; the per-particle loop then reads raw bytes.
    std::size_t next = 0;
    for (std::size_t l = 0; l < layout.lists.size(); ++l) {
        const List& list = layout.lists[l];
        if (!list.hasPositions())
            continue;
        const std::uint64_t stride = list.stride();
        ByteCursor(bytes.substr(list.dataOffset), entry.offset + list.dataOffset, displayName)
            .requireElements(list.count, stride, "particle data");
        const char* particle = bytes.data() + list.dataOffset;
        for (std::uint64_t p = 0; p < list.count; ++p, ++next, particle += stride) {
            const char* field = particle;
            glm::dvec3 position;
            float particleRadius = list.globalRadius;
            switch (list.vertexType) {
            case 1:
                for (int axis = 0; axis < 3; ++axis)
                    position[axis] = loadAndAdvance<float>(field);
                break;
            case 2:
                for (int axis = 0; axis < 3; ++axis)
                    position[axis] = loadAndAdvance<float>(field);
                particleRadius = loadAndAdvance<float>(field);
                break;
            case 3:
                for (int axis = 0; axis < 3; ++axis)
                    position[axis] = loadAndAdvance<std::int16_t>(field);
                break;
            default:
                for (int axis = 0; axis < 3; ++axis)
                    position[axis] = loadAndAdvance<double>(field);
                break;
            }
            if (!std::isfinite(position.x) || !std::isfinite(position.y) ||
                !std::isfinite(position.z))
                throw Error("particle " + std::to_string(p) + " of list " + std::to_string(l + 1) +
                                " is not at a finite position",
                            ErrorContext::atByte(displayName,
                                                 static_cast<std::int64_t>(
                                                     entry.offset + list.dataOffset + p * stride),
                                                 "position"));

            std::array<float, 4> rgba{kNone, kNone, kNone, kNone};
            float value = kNone;
            switch (list.colourType) {
            case 0:
                for (int c = 0; c < 4; ++c)
                    rgba[c] = unitChannel(list.globalColour[c]);
                break;
            case 1:
            case 2:
                for (int c = 0; c < (list.colourType == 1 ? 3 : 4); ++c)
                    rgba[c] = unitChannel(loadAndAdvance<std::uint8_t>(field));
                if (list.colourType == 1)
                    rgba[3] = 1.0f;
                break;
            case 3:
                value = loadAndAdvance<float>(field);
                break;
            case 4:
            case 5:
                for (int c = 0; c < (list.colourType == 4 ? 3 : 4); ++c)
                    rgba[c] = loadAndAdvance<float>(field);
                if (list.colourType == 4)
                    rgba[3] = 1.0f;
                break;
            case 6:
                for (int c = 0; c < 4; ++c)
                    rgba[c] = unitChannel(loadAndAdvance<std::uint16_t>(field));
                break;
            default:
                value = static_cast<float>(loadAndAdvance<double>(field));
                break;
            }

            frame.ids[next] = static_cast<std::int64_t>(next) + 1;
            frame.positions[next] = position;
            frame.typeIndices[next] = static_cast<std::uint32_t>(l);
            radius[next] = particleRadius;
            if (anyIntensity)
                intensity[next] = value;
            if (anyColour)
                for (int c = 0; c < 4; ++c)
                    colour[c][next] = rgba[c];
        }
    }

    frame.columns.push_back({"radius", std::move(radius)});
    if (anyIntensity)
        frame.columns.push_back({"intensity", std::move(intensity)});
    if (anyColour) {
        constexpr std::array<const char*, 4> names{"colour.r", "colour.g", "colour.b", "colour.a"};
        for (int c = 0; c < 4; ++c)
            frame.columns.push_back({names[c], std::move(colour[c])});
    }

    if (!frame.positions.empty()) {
        glm::dvec3 low = frame.positions.front(), high = low;
        for (const glm::dvec3& p : frame.positions) {
            low = glm::min(low, p);
            high = glm::max(high, p);
        }
        frame.box = Box::orthogonal(low, high, {false, false, false});
    }
    return frame;
}

const TrajectoryFormat& mmpldFormat() {
    static const MmpldFormat format;
    return format;
}

} // namespace coalesce::model::io
