#pragma once
// The cluster ellipsoids the 3D view shows for a frame, with the particles each stands for
// (indices into the frame): what picking an ellipsoid selects, what a Ctrl+click toggles,
// which ellipsoids the selection marks with a halo. Pure data, no GL.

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

    // The ellipsoids more than half of whose members are among `selectedParticles`
    // (ascending): a selection made of those particles, by a click on the ellipsoid or on
    // another criterion's cluster sharing most of them, marks the ellipsoid.
    std::vector<std::size_t> selectedBy(std::span<const std::size_t> selectedParticles) const;
    // The members whose selection a Ctrl+click on the ellipsoid flips: those selected when
    // the ellipsoid counts as selected (it leaves the selection), else the others (it joins).
    std::vector<std::size_t> toggledBy(std::size_t ellipsoid,
                                       std::span<const std::size_t> selectedParticles) const;

private:
    static constexpr std::uint32_t kNoEllipsoid = ~std::uint32_t{0};
    // Per ellipsoid, how many of `particles` (ascending) are its members.
    std::vector<std::size_t> memberCounts(std::span<const std::size_t> particles) const;

    ClusterGlyphs glyphs_;
    std::vector<std::uint32_t> ellipsoidOfParticle_; // kNoEllipsoid for the others
    std::vector<std::size_t> sizes_;                 // members per ellipsoid
};

} // namespace coalesce::views
