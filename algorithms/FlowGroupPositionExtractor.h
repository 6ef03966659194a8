#pragma once
// The mean positions of a run's flow groups at their two ends (ARCHITECTURE.md §6, §7), found
// while the frames stream through ClusterAnalysis in order, so no frame is read twice. Per frame
// it records where every molecule was that left its track since the previous frame (from the
// previous frame, which it keeps) and where every molecule was that joined a track (from this
// frame). A flow group's molecules left track e at t_e and joined track v at t_v, so each has
// both records; finish() averages them per group. Not thread-safe (one extractor per run).
//
// A departure is unwrapped about the centre of the cluster the molecule left, an arrival about
// the centre of the cluster it joined (minimum image): all members of a group share both
// clusters, so the means stay among the members when a cluster straddles a periodic face. The
// mean arrival is then moved to its periodic image nearest the mean departure (the box at t_v).
// Memory: one record (ID and position, 32 bytes) per molecule and change of track, and a copy
// of the previous frame (ids, labels, positions: 36 bytes per particle).

#include "model/data/Box.h"
#include "model/data/ClusterLabels.h"
#include "model/data/ClusterProperties.h"
#include "model/data/FlowGroupPositions.h"
#include "model/data/FlowGroups.h"
#include "model/data/JaggedArray.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace coalesce::algorithms {

class FlowGroupPositionExtractor {
public:
    // One frame as the analysis has it; read during addFrame() only.
    struct Frame {
        std::span<const std::int64_t> ids;
        const model::ClusterLabels& labels;
        std::span<const std::uint32_t> trackOfCluster; // the track of cluster k at [k - 1]
        // Per particle where it is: an atom's position, or for a run on molecules the centre
        // of mass of its molecule.
        std::span<const glm::dvec3> positions;
        const model::ClusterProperties& clusters; // their centres are the unwrapping references
        const model::Box& box;
    };

    // Adds the next frame. Throws model::Error (leaving the extractor unchanged) when the
    // frame's parts disagree in particle or cluster count, or a new particle set repeats an ID.
    void addFrame(const Frame& frame);
    std::size_t frameCount() const { return boxes_.size(); }

    // Per group of `groups` (the run's, extracted from the same frames) its mean positions.
    // Throws model::Error when a group does not fit the frames (a frame beyond those added, a
    // member without its record). The extractor is left empty, ready for a new run.
    model::FlowGroupPositions finish(const model::FlowGroups& groups);

    std::size_t memoryBytes() const;

private:
    static constexpr std::uint32_t kNoTrack = UINT32_MAX;
    struct Record {
        std::int64_t id = 0;
        glm::dvec3 position{0.0};
    };

    void validate(const Frame& frame, bool sameParticles) const;
    std::uint32_t trackOf(const Frame& frame, std::size_t particle) const;
    std::uint32_t previousTrackOf(std::size_t particle) const;
    // The molecule's position unwrapped about the centre of its cluster `label` (> 0).
    static glm::dvec3 unwrapped(const glm::dvec3& position, const glm::dvec3& centre,
                                const model::Box& box);
    void depart(std::size_t previousParticle);
    void arrive(const Frame& frame, std::size_t particle);
    void keepAsPrevious(const Frame& frame, bool sameParticles);
    // Mean position of `members` among the records of one frame (sorted by ID).
    glm::dvec3 meanOf(std::span<const Record> records, std::span<const std::int64_t> members,
                      const char* what, std::size_t frame) const;

    model::JaggedArray<Record> departures_; // row f: left its track between f and f + 1
    model::JaggedArray<Record> arrivals_;   // row f: joined a track between f - 1 and f
    std::vector<model::Box> boxes_;         // per frame

    // The previous frame.
    std::vector<std::int64_t> previousIds_;
    std::vector<std::uint32_t> previousLabels_;
    std::vector<std::uint32_t> previousTracks_; // per cluster
    std::vector<glm::dvec3> previousPositions_;
    std::vector<glm::dvec3> previousCentres_; // per cluster
};

} // namespace coalesce::algorithms
