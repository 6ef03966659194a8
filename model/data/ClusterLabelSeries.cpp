#include "model/data/ClusterLabelSeries.h"

#include "model/data/Error.h"
#include "model/data/ParticleIdOrder.h"

#include <algorithm>
#include <functional>
#include <string>

namespace coalesce::model {

namespace {

void putVarint(std::vector<std::uint8_t>& out, std::uint64_t value) {
    while (value >= 0x80) {
        out.push_back(static_cast<std::uint8_t>(value | 0x80));
        value >>= 7;
    }
    out.push_back(static_cast<std::uint8_t>(value));
}

// getVarint for bytes from outside: false when [p, end) ends inside the value or the value
// does not fit 64 bits.
bool getCheckedVarint(const std::uint8_t*& p, const std::uint8_t* end, std::uint64_t& value) {
    value = 0;
    for (int shift = 0; p < end && shift < 64; shift += 7) {
        const std::uint64_t bits = *p & 0x7f;
        const bool more = *p++ & 0x80;
        if (shift == 63 && bits > 1)
            return false;
        value |= bits << shift;
        if (!more)
            return true;
    }
    return false;
}

} // namespace

void ClusterLabelSeries::append(std::span<const std::int64_t> ids, const ClusterLabels& labels) {
    const std::size_t n = ids.size();
    if (labels.particleCount() != n)
        throw Error("frame " + std::to_string(frames_.size()) + " has " + std::to_string(n) +
                        " particle IDs but " + std::to_string(labels.particleCount()) + " labels",
                    ErrorContext::inFile({}, "labels"));
    const ParticleIdOrder order = ascendingIdOrder(ids, "frame " + std::to_string(frames_.size()));

    Encoded encoded;
    encoded.clusterCount = static_cast<std::uint32_t>(labels.clusterCount());
    // Most frames of a run have the particle set of the previous one: share it.
    const auto* previous = frames_.empty() ? nullptr : frames_.back().ids.get();
    bool sameIds = previous && previous->size() == n;
    for (std::size_t k = 0; sameIds && k < n; ++k)
        sameIds = ids[order(k)] == (*previous)[k];
    if (sameIds) {
        encoded.ids = frames_.back().ids;
    } else {
        auto sorted = std::make_shared<std::vector<std::int64_t>>(n);
        for (std::size_t k = 0; k < n; ++k)
            (*sorted)[k] = ids[order(k)];
        encoded.ids = std::move(sorted);
    }
    std::uint64_t zeros = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t label = labels.label(order(k));
        if (label == 0) {
            ++zeros;
            continue;
        }
        putVarint(encoded.labels, zeros);
        putVarint(encoded.labels, label);
        zeros = 0;
    }
    encoded.labels.shrink_to_fit();
    frames_.push_back(std::move(encoded));
}

ClusterLabelSeries::Frame ClusterLabelSeries::frame(std::size_t index) const {
    const Encoded& encoded = frames_.at(index);
    std::vector<std::uint32_t> labels(encoded.ids->size(), 0);
    const std::uint8_t* p = encoded.labels.data();
    const std::uint8_t* end = p + encoded.labels.size();
    // Every stream was checked on its way in (append() wrote it, appendEncoded() verified it).
    for (std::size_t i = 0; p < end; ++i) {
        i += readVarint(p);
        labels[i] = static_cast<std::uint32_t>(readVarint(p));
    }
    return {encoded.ids, ClusterLabels::fromLabels(std::move(labels), encoded.clusterCount)};
}

std::vector<std::int64_t>
ClusterLabelSeries::membersOf(std::size_t index, std::span<const std::uint32_t> clusters) const {
    const std::uint32_t count = frames_.at(index).clusterCount;
    std::vector<std::uint8_t> wanted(std::size_t(count) + 1, 0);
    for (const std::uint32_t cluster : clusters)
        if (cluster >= 1 && cluster <= count)
            wanted[cluster] = 1;
    std::vector<std::int64_t> members;
    forEachClustered(index, [&](std::int64_t id, std::uint32_t label) {
        if (wanted[label])
            members.push_back(id);
    });
    return members;
}

std::vector<std::uint32_t> ClusterLabelSeries::labelsFor(std::size_t index,
                                                         std::span<const std::int64_t> ids) const {
    const Frame decoded = frame(index);
    const std::vector<std::int64_t>& sorted = *decoded.ids;
    std::vector<std::uint32_t> out(ids.size(), 0);
    for (std::size_t k = 0; k < ids.size(); ++k) {
        const auto it = std::lower_bound(sorted.begin(), sorted.end(), ids[k]);
        if (it != sorted.end() && *it == ids[k])
            out[k] = decoded.labels.label(std::size_t(it - sorted.begin()));
    }
    return out;
}

ClusterLabelSeries::EncodedFrame ClusterLabelSeries::encodedFrame(std::size_t index) const {
    const Encoded& encoded = frames_.at(index);
    return {encoded.ids, encoded.labels, encoded.clusterCount};
}

void ClusterLabelSeries::appendEncoded(std::shared_ptr<const std::vector<std::int64_t>> ids,
                                       std::span<const std::uint8_t> labels,
                                       std::uint32_t clusterCount) {
    const std::string frameName = "frame " + std::to_string(frames_.size());
    if (!ids)
        throw Error(frameName + " has no particle IDs", ErrorContext::inFile({}, "id"));
    // A vector shared with the previous frame was checked when that frame was appended.
    if (frames_.empty() || frames_.back().ids != ids) {
        const auto repeat = std::adjacent_find(ids->begin(), ids->end(), std::greater_equal<>());
        if (repeat != ids->end())
            throw Error("the particle IDs of " + frameName + " are not strictly ascending",
                        ErrorContext::inFile({}, "id", std::to_string(*std::next(repeat))));
    }
    const std::size_t n = ids->size();
    // Every cluster has a particle: this bounds the allocation below by the frame's size.
    if (clusterCount > n)
        throw Error(frameName + " has " + std::to_string(clusterCount) + " clusters but only " +
                        std::to_string(n) + " particles",
                    ErrorContext::inFile({}, "cluster count", std::to_string(clusterCount)));
    std::vector<std::uint32_t> sizes(clusterCount, 0);
    const std::uint8_t* const begin = labels.data();
    const std::uint8_t* const end = begin + labels.size();
    const auto damaged = [&](const std::uint8_t* at, const std::string& why) {
        return Error("the label stream of " + frameName + " is damaged at its byte " +
                         std::to_string(at - begin) + ": " + why,
                     ErrorContext::inFile({}, "labels"));
    };
    std::uint64_t next = 0; // the first particle the stream has not covered yet
    for (const std::uint8_t* p = begin; p < end;) {
        const std::uint8_t* const pair = p;
        std::uint64_t gap = 0;
        std::uint64_t label = 0;
        if (!getCheckedVarint(p, end, gap) || !getCheckedVarint(p, end, label))
            throw damaged(pair, "it ends inside a value, or a value exceeds 64 bits");
        if (gap >= n - next)
            throw damaged(pair, "it skips past the last of " + std::to_string(n) + " particles");
        if (label == 0 || label > clusterCount)
            throw damaged(pair, "label " + std::to_string(label) + " is not in 1.." +
                                    std::to_string(clusterCount));
        next += gap + 1;
        ++sizes[label - 1];
    }
    const auto empty = std::find(sizes.begin(), sizes.end(), 0u);
    if (empty != sizes.end())
        throw Error("cluster " + std::to_string(empty - sizes.begin() + 1) + " of " + frameName +
                        " has no particles",
                    ErrorContext::inFile({}, "labels"));
    frames_.push_back({std::move(ids), {labels.begin(), labels.end()}, clusterCount});
}

std::size_t ClusterLabelSeries::memoryBytes() const {
    std::size_t bytes = frames_.capacity() * sizeof(Encoded);
    const std::vector<std::int64_t>* counted = nullptr;
    for (const Encoded& encoded : frames_) {
        bytes += encoded.labels.capacity();
        if (encoded.ids.get() != counted)
            bytes += encoded.ids->capacity() * sizeof(std::int64_t);
        counted = encoded.ids.get();
    }
    return bytes;
}

} // namespace coalesce::model
