#pragma once
// How the particle view colours spheres: by type (the type table's colours), by a
// per-particle quantity through a ColourMap, or categorically by the cluster / track of a
// cluster run, with vapour shown, dimmed or hidden. A plain value type; values() and
// categories() read a frame (and run) without keeping them. Colours are sRGB in [0, 1].

#include "model/data/ClusterRun.h"
#include "model/data/ParticleFrame.h"
#include "views/ColourMap.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace coalesce::views {

// How particles in no cluster (label 0) are drawn when colouring by cluster or track.
enum class VapourStyle { Show, Dim, Hide };

struct Colouring {
    enum class Source {
        Type,
        Column,
        VelocityMagnitude,
        VelocityX,
        VelocityY,
        VelocityZ,
        Cluster, // the particle's cluster number in the shown frame of a run
        Track,   // the track of that cluster: one colour through all frames
    };

    Source source = Source::Type;
    std::string column; // the FloatColumn's name when source == Column
    ColourMap map{ColourMap::Kind::Viridis};
    std::optional<ValueRange> range; // fixed range; empty: the frame's min..max
    std::string runTitle;            // the run's title when source is Cluster or Track
    VapourStyle vapour = VapourStyle::Show;

    static Colouring byType() { return {}; }
    static Colouring byColumn(std::string name, ColourMap::Kind map = ColourMap::Kind::Viridis);
    static Colouring byQuantity(Source source, ColourMap::Kind map = ColourMap::Kind::Viridis);
    // `source` is Cluster or Track.
    static Colouring byClusters(Source source, std::string runTitle,
                                VapourStyle vapour = VapourStyle::Show);

    bool usesColourMap() const { return source != Source::Type && !usesClusters(); }
    bool usesClusters() const { return source == Source::Cluster || source == Source::Track; }
    // What the legend and the menu show: "type", the column's name, "|v|", "vx", ...,
    // "track (geometric d=1.5 n≥4)".
    std::string label() const;

    // Every quantity of `frame` one can colour by (velocity entries only with velocities),
    // and the cluster and track entries of `run` when one is given.
    static std::vector<Colouring> available(const model::ParticleFrame& frame,
                                            const model::ClusterRun* run = nullptr);

    // Per-particle values of the quantity; empty when the frame lacks it (or for Type,
    // Cluster and Track).
    std::vector<float> values(const model::ParticleFrame& frame) const;
    // The fixed range, or min..max of the finite values; nullopt when there are none.
    std::optional<ValueRange> effectiveRange(const std::vector<float>& values) const;

    // Per particle of `frame`, in its order: the cluster number (Cluster) or the track ID + 1
    // (Track) in `run`, 0 for vapour. nullopt for the other sources and when the run has no
    // frame with this frame's timestep (a frame of another data set).
    std::optional<std::vector<std::uint32_t>> categories(const model::ParticleFrame& frame,
                                                         const model::ClusterRun& run) const;

    // The categorical colour of category `id` (a cluster number or track ID + 1): a pure
    // function of the id, so a track keeps its colour through all frames. Hues advance by
    // the golden angle in OKLCH and lightness cycles through three levels, so neighbouring
    // ids differ clearly; chroma stays high enough to tell every colour from grey, and
    // lightness keeps them off dark backgrounds.
    static glm::vec3 categoryColour(std::uint32_t id);
    // Every vapour particle's colour (before dimming): a neutral grey darker than every
    // category colour. Never a type colour, which a category colour may resemble: vapour must
    // not pass for a cluster.
    static glm::vec3 vapourColour();
    // A vapour particle's colour under VapourStyle::Dim: desaturated and blended most of
    // the way towards the background, so clusters stand out.
    static glm::vec3 dimmed(const glm::vec3& colour, const glm::vec3& background);

    bool operator==(const Colouring&) const = default;
};

} // namespace coalesce::views
