#include "model/data/ClusterTracks.h"

#include <utility>

namespace coalesce::model {

std::size_t TrackEventList::memoryBytes() const {
    return headers_.capacity() * sizeof(Header) + from_.memoryBytes() + to_.memoryBytes();
}

ClusterTracks::ClusterTracks(std::vector<std::vector<std::uint32_t>> trackOfCluster,
                             std::vector<std::size_t> firstFrames, JaggedArray<std::uint32_t> sizes,
                             TrackEventList events)
    : trackOfCluster_(std::move(trackOfCluster)), firstFrames_(std::move(firstFrames)),
      sizes_(std::move(sizes)), events_(std::move(events)) {}

std::size_t ClusterTracks::memoryBytes() const {
    std::size_t bytes = trackOfCluster_.capacity() * sizeof(std::vector<std::uint32_t>);
    for (const auto& frame : trackOfCluster_)
        bytes += frame.capacity() * sizeof(std::uint32_t);
    return bytes + firstFrames_.capacity() * sizeof(std::size_t) + sizes_.memoryBytes() +
           events_.memoryBytes();
}

} // namespace coalesce::model
