#include "algorithms/FlowGroupPositionExtractor.h"

#include "algorithms/OverlapMatrix.h"
#include "model/data/Error.h"

#include <algorithm>
#include <string>
#include <unordered_map>

namespace coalesce::algorithms {

namespace {

model::Error frameError(const std::string& message, const char* field, std::size_t value) {
    return model::Error("flow group positions: " + message,
                        model::ErrorContext::inFile({}, field, std::to_string(value)));
}

} // namespace

void FlowGroupPositionExtractor::validate(const Frame& frame, bool sameParticles) const {
    const std::size_t n = frame.ids.size();
    if (frame.labels.particleCount() != n || frame.positions.size() != n)
        throw frameError("frame " + std::to_string(frameCount()) + " has " + std::to_string(n) +
                             " IDs, " + std::to_string(frame.labels.particleCount()) +
                             " labels and " + std::to_string(frame.positions.size()) + " positions",
                         "particles", n);
    const std::size_t k = frame.labels.clusterCount();
    if (frame.trackOfCluster.size() != k || frame.clusters.clusterCount() != k)
        throw frameError("frame " + std::to_string(frameCount()) + " has " + std::to_string(k) +
                             " clusters but " + std::to_string(frame.trackOfCluster.size()) +
                             " tracks and " + std::to_string(frame.clusters.clusterCount()) +
                             " cluster records",
                         "clusters", k);
    if (!sameParticles)
        OverlapMatrix::requireUniqueIds(frame.ids);
}

std::uint32_t FlowGroupPositionExtractor::trackOf(const Frame& frame, std::size_t particle) const {
    const std::uint32_t label = frame.labels.label(particle);
    return label == 0 ? kNoTrack : frame.trackOfCluster[label - 1];
}

std::uint32_t FlowGroupPositionExtractor::previousTrackOf(std::size_t particle) const {
    const std::uint32_t label = previousLabels_[particle];
    return label == 0 ? kNoTrack : previousTracks_[label - 1];
}

glm::dvec3 FlowGroupPositionExtractor::unwrapped(const glm::dvec3& position,
                                                 const glm::dvec3& centre, const model::Box& box) {
    return centre + box.minimumImage(position - centre);
}

// The molecule was in a track at the previous frame and is not in it now.
void FlowGroupPositionExtractor::depart(std::size_t previousParticle) {
    const glm::dvec3& centre = previousCentres_[previousLabels_[previousParticle] - 1];
    departures_.appendToLastRow(
        {previousIds_[previousParticle],
         unwrapped(previousPositions_[previousParticle], centre, boxes_.back())});
}

// The molecule is in a track now and was not in it at the previous frame.
void FlowGroupPositionExtractor::arrive(const Frame& frame, std::size_t particle) {
    const glm::dvec3& centre = frame.clusters.cluster(frame.labels.label(particle)).centre;
    arrivals_.appendToLastRow(
        {frame.ids[particle], unwrapped(frame.positions[particle], centre, frame.box)});
}

void FlowGroupPositionExtractor::keepAsPrevious(const Frame& frame, bool sameParticles) {
    if (!sameParticles)
        previousIds_.assign(frame.ids.begin(), frame.ids.end());
    previousLabels_ = frame.labels.labels();
    previousTracks_.assign(frame.trackOfCluster.begin(), frame.trackOfCluster.end());
    previousPositions_.assign(frame.positions.begin(), frame.positions.end());
    previousCentres_.clear();
    for (const model::ClusterRecord& record : frame.clusters.clusters())
        previousCentres_.push_back(record.centre);
    boxes_.push_back(frame.box);
}

void FlowGroupPositionExtractor::addFrame(const Frame& frame) {
    const bool sameParticles = frameCount() > 0 && std::ranges::equal(frame.ids, previousIds_);
    validate(frame, sameParticles);
    arrivals_.startRow();
    if (frameCount() > 0) {
        departures_.startRow(); // of the previous frame
        const auto compare = [&](std::size_t particle, std::size_t previous, bool wasThere) {
            const std::uint32_t before = wasThere ? previousTrackOf(previous) : kNoTrack;
            const std::uint32_t now = trackOf(frame, particle);
            if (before == now)
                return;
            if (before != kNoTrack)
                depart(previous);
            if (now != kNoTrack)
                arrive(frame, particle);
        };
        if (sameParticles) {
            for (std::size_t i = 0; i < frame.ids.size(); ++i)
                compare(i, i, true);
        } else {
            // Another particle set: molecules are joined by ID, and those that vanished
            // leave their track as evaporation would (FlowGroupExtractor's rule).
            std::unordered_map<std::int64_t, std::size_t> previousIndex;
            previousIndex.reserve(previousIds_.size());
            for (std::size_t j = 0; j < previousIds_.size(); ++j)
                previousIndex.emplace(previousIds_[j], j);
            std::vector<bool> present(previousIds_.size(), false);
            for (std::size_t i = 0; i < frame.ids.size(); ++i) {
                const auto found = previousIndex.find(frame.ids[i]);
                const bool wasThere = found != previousIndex.end();
                if (wasThere)
                    present[found->second] = true;
                compare(i, wasThere ? found->second : 0, wasThere);
            }
            for (std::size_t j = 0; j < previousIds_.size(); ++j)
                if (!present[j] && previousTrackOf(j) != kNoTrack)
                    depart(j);
        }
        // By ID, for finish()'s look-ups; frames need not be sorted by ID.
        const auto byId = [](const Record& a, const Record& b) { return a.id < b.id; };
        std::ranges::sort(departures_.mutableRow(departures_.size() - 1), byId);
        std::ranges::sort(arrivals_.mutableRow(arrivals_.size() - 1), byId);
    }
    keepAsPrevious(frame, sameParticles);
}

glm::dvec3 FlowGroupPositionExtractor::meanOf(std::span<const Record> records,
                                              std::span<const std::int64_t> members,
                                              const char* what, std::size_t frame) const {
    glm::dvec3 sum(0.0);
    for (const std::int64_t id : members) {
        const auto at = std::ranges::lower_bound(records, id, {}, &Record::id);
        if (at == records.end() || at->id != id)
            throw frameError("molecule " + std::to_string(id) + " has no " + what +
                                 " recorded at frame " + std::to_string(frame),
                             "frame", frame);
        sum += at->position;
    }
    return members.empty() ? sum : sum / double(members.size());
}

model::FlowGroupPositions FlowGroupPositionExtractor::finish(const model::FlowGroups& groups) {
    model::HugePageVector<model::FlowGroupPlace> places;
    places.reserve(groups.groupCount());
    for (const model::FlowGroup& group : groups.groups()) {
        if (group.toFrame >= frameCount() || group.fromFrame >= group.toFrame)
            throw frameError("a flow group from frame " + std::to_string(group.fromFrame) +
                                 " to frame " + std::to_string(group.toFrame) + " does not fit " +
                                 std::to_string(frameCount()) + " frames",
                             "frame", group.toFrame);
        model::FlowGroupPlace place;
        place.departure =
            meanOf(departures_[group.fromFrame], group.members, "departure", group.fromFrame);
        const glm::dvec3 arrival =
            meanOf(arrivals_[group.toFrame], group.members, "arrival", group.toFrame);
        place.arrival =
            place.departure + boxes_[group.toFrame].minimumImage(arrival - place.departure);
        places.push_back(place);
    }
    *this = FlowGroupPositionExtractor();
    return model::FlowGroupPositions(std::move(places));
}

std::size_t FlowGroupPositionExtractor::memoryBytes() const {
    return departures_.memoryBytes() + arrivals_.memoryBytes() +
           boxes_.capacity() * sizeof(model::Box) + previousIds_.capacity() * sizeof(std::int64_t) +
           (previousLabels_.capacity() + previousTracks_.capacity()) * sizeof(std::uint32_t) +
           (previousPositions_.capacity() + previousCentres_.capacity()) * sizeof(glm::dvec3);
}

} // namespace coalesce::algorithms
