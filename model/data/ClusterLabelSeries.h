#pragma once
// The cluster labels of every frame of a run, stored compactly so that 10^6 particles ×
// 1000 frames fit in memory: per frame the particle IDs in ascending order (one shared copy
// while the ID set does not change) and the non-zero labels as a varint stream of
// (zeros skipped, label) pairs. Appending is for the builder of a run only; once the series
// is published in a ClusterRun it is immutable and thread-safe to read.

#include "model/data/ClusterLabels.h"

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace coalesce::model {

class ClusterLabelSeries {
public:
    // One decoded frame: IDs ascending, labels[i] the cluster of ids[i] (0 = no cluster),
    // numbered as the frame's ClusterLabels numbered them.
    struct Frame {
        std::shared_ptr<const std::vector<std::int64_t>> ids;
        ClusterLabels labels;
    };

    // Adds the next frame; `ids[i]` is the ID of the particle labelled labels.label(i). Throws
    // Error when the lengths differ or an ID repeats (the series is then unchanged).
    void append(std::span<const std::int64_t> ids, const ClusterLabels& labels);

    std::size_t frameCount() const { return frames_.size(); }
    Frame frame(std::size_t index) const; // throws std::out_of_range
    std::size_t clusterCount(std::size_t index) const { return frames_.at(index).clusterCount; }
    // The labels of frame `index` for particles given in another order (e.g. a frame's own
    // order): 0 for an ID the frame does not have.
    std::vector<std::uint32_t> labelsFor(std::size_t index,
                                         std::span<const std::int64_t> ids) const;
    // Calls visit(id, label) for every particle of frame `index` that is in a cluster, in
    // ascending ID order, reading only the label stream (the vapour costs nothing): what
    // selections resolve by, frame after frame. Throws std::out_of_range.
    template <typename Visit> void forEachClustered(std::size_t index, Visit&& visit) const {
        const Encoded& encoded = frames_.at(index);
        const std::int64_t* const ids = encoded.ids->data();
        const std::uint8_t* p = encoded.labels.data();
        const std::uint8_t* const end = p + encoded.labels.size();
        // Every stream was checked on its way in (append() wrote it, appendEncoded() verified it).
        for (std::size_t i = 0; p < end; ++i) {
            i += static_cast<std::size_t>(readVarint(p));
            visit(ids[i], static_cast<std::uint32_t>(readVarint(p)));
        }
    }
    // The IDs (ascending) of the particles of frame `index` in any of `clusters` (cluster
    // numbers in any order; numbers the frame lacks match nothing). Throws std::out_of_range.
    std::vector<std::int64_t> membersOf(std::size_t index,
                                        std::span<const std::uint32_t> clusters) const;
    // Bytes held, for memory reports and tests of compactness.
    std::size_t memoryBytes() const;

    // One frame as stored, for writers of results files: `labels` is the varint stream of
    // (zeros skipped, label) pairs over `ids`, valid while the series lives. Consecutive frames
    // with the same particle set share one `ids` vector.
    struct EncodedFrame {
        std::shared_ptr<const std::vector<std::int64_t>> ids;
        std::span<const std::uint8_t> labels;
        std::uint32_t clusterCount = 0;
    };
    EncodedFrame encodedFrame(std::size_t index) const; // throws std::out_of_range
    // Adds a frame as encodedFrame() gave it, e.g. read back from a file. Checks everything,
    // so that damaged bytes cannot make frame() return garbage: IDs strictly ascending (not
    // rechecked when `ids` is the previous frame's vector), each gap within the frame, each
    // label in 1..clusterCount, every cluster non-empty, the stream ending after a whole pair.
    // Throws Error naming the field otherwise; the series is then unchanged.
    void appendEncoded(std::shared_ptr<const std::vector<std::int64_t>> ids,
                       std::span<const std::uint8_t> labels, std::uint32_t clusterCount);

private:
    // One value of a stream known to be complete. Most gaps and labels take one byte or two:
    // those are read without a loop.
    static std::uint64_t readVarint(const std::uint8_t*& p) {
        const std::uint8_t first = *p++;
        if (!(first & 0x80))
            return first;
        const std::uint8_t second = *p++;
        std::uint64_t value = std::uint64_t(first & 0x7f) | std::uint64_t(second & 0x7f) << 7;
        if (!(second & 0x80))
            return value;
        for (int shift = 14;; shift += 7) {
            const std::uint8_t byte = *p++;
            value |= std::uint64_t(byte & 0x7f) << shift;
            if (!(byte & 0x80))
                return value;
        }
    }

    struct Encoded {
        std::shared_ptr<const std::vector<std::int64_t>> ids;
        std::vector<std::uint8_t> labels; // varint (gap, label) pairs
        std::uint32_t clusterCount = 0;
    };
    std::vector<Encoded> frames_;
};

} // namespace coalesce::model
