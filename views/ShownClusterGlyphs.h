#pragma once
// The cluster ellipsoids the 3D view shows for a frame, with the particles each stands for
// (indices into the frame): what picking an ellipsoid selects, what a Ctrl+click toggles,
// which ellipsoids stand for the clusters to mark with a halo. Pure data, no GL.

#include "views/ClusterEllipsoids.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace coalesce::views {

class ShownClusterGlyphs {
public:
    ShownClusterGlyphs() = default;
    // `particleCategories`: per particle of the frame, its Colouring::categories() value; an
    // ellipsoid's members are the particles of its category.
    ShownClusterGlyphs(ClusterGlyphs glyphs, std::span<const std::uint32_t> particleCategories);

    const std::vector<render::Ellipsoid>& ellipsoids() const { return glyphs_.ellipsoids; }
    std::size_t size() const { return glyphs_.ellipsoids.size(); }
    std::size_t runFrame() const { return glyphs_.runFrame; }
    // The cluster number (in runFrame()) of ellipsoid `ellipsoid`.
    std::uint32_t cluster(std::size_t ellipsoid) const { return glyphs_.clusters.at(ellipsoid); }
    // Ascending; empty for an index out of range.
    std::vector<std::size_t> members(std::size_t ellipsoid) const;
    // The members of all these ellipsoids, ascending, in one pass over the particles;
    // indices out of range count for nothing.
    std::vector<std::size_t> members(std::span<const std::size_t> ellipsoids) const;
    // Whether the particle is one an ellipsoid stands for (and so not drawn itself).
    bool isMember(std::size_t particle) const;

    // The ellipsoids (ascending) of these clusters (ascending cluster numbers of the run's
    // frame `runFrame`); none when the glyphs show another frame.
    std::vector<std::size_t> ellipsoidsOf(std::size_t runFrame,
                                          std::span<const std::uint32_t> clusters) const;
    // The members whose selection a Ctrl+click on the ellipsoid flips: those selected when
    // more than half of them are (it leaves the selection), else the others (it joins).
    std::vector<std::size_t> toggledBy(std::size_t ellipsoid,
                                       std::span<const std::size_t> selectedParticles) const;

private:
    static constexpr std::uint32_t kNoEllipsoid = ~std::uint32_t{0};

    ClusterGlyphs glyphs_;
    std::vector<std::uint32_t> ellipsoidOfParticle_; // kNoEllipsoid for the others
    std::vector<std::size_t> sizes_;                 // members per ellipsoid
};

} // namespace coalesce::views
