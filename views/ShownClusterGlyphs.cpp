#include "views/ShownClusterGlyphs.h"

#include <algorithm>
#include <iterator>
#include <utility>

namespace coalesce::views {

ShownClusterGlyphs::ShownClusterGlyphs(ClusterGlyphs glyphs,
                                       std::span<const std::uint32_t> particleCategories)
    : glyphs_(std::move(glyphs)), sizes_(glyphs_.ellipsoids.size(), 0) {
    const std::uint32_t maxCategory =
        glyphs_.categories.empty()
            ? 0
            : *std::max_element(glyphs_.categories.begin(), glyphs_.categories.end());
    std::vector<std::uint32_t> ellipsoidOfCategory(std::size_t(maxCategory) + 1, kNoEllipsoid);
    for (std::size_t e = 0; e < glyphs_.categories.size(); ++e)
        ellipsoidOfCategory[glyphs_.categories[e]] = static_cast<std::uint32_t>(e);
    ellipsoidOfParticle_.assign(particleCategories.size(), kNoEllipsoid);
    for (std::size_t i = 0; i < particleCategories.size(); ++i) {
        const std::uint32_t category = particleCategories[i];
        // Category 0 is vapour, never an ellipsoid's.
        if (category == 0 || category > maxCategory)
            continue;
        const std::uint32_t e = ellipsoidOfCategory[category];
        ellipsoidOfParticle_[i] = e;
        if (e != kNoEllipsoid)
            ++sizes_[e];
    }
}

std::vector<std::size_t> ShownClusterGlyphs::members(std::size_t ellipsoid) const {
    return members(std::span(&ellipsoid, 1));
}

std::vector<std::size_t>
ShownClusterGlyphs::members(std::span<const std::size_t> ellipsoids) const {
    std::vector<bool> wanted(size(), false);
    std::size_t count = 0;
    for (const std::size_t e : ellipsoids)
        if (e < size() && !wanted[e]) {
            wanted[e] = true;
            count += sizes_[e];
        }
    std::vector<std::size_t> out;
    out.reserve(count);
    for (std::size_t i = 0; i < ellipsoidOfParticle_.size() && out.size() < count; ++i)
        if (isMember(i) && wanted[ellipsoidOfParticle_[i]])
            out.push_back(i);
    return out;
}

bool ShownClusterGlyphs::isMember(std::size_t particle) const {
    return particle < ellipsoidOfParticle_.size() && ellipsoidOfParticle_[particle] != kNoEllipsoid;
}

std::vector<std::size_t>
ShownClusterGlyphs::ellipsoidsOf(std::size_t runFrame,
                                 std::span<const std::uint32_t> clusters) const {
    std::vector<std::size_t> ellipsoids;
    if (runFrame != glyphs_.runFrame)
        return ellipsoids;
    for (std::size_t e = 0; e < size(); ++e)
        if (std::binary_search(clusters.begin(), clusters.end(), glyphs_.clusters[e]))
            ellipsoids.push_back(e);
    return ellipsoids;
}

std::vector<std::size_t>
ShownClusterGlyphs::toggledBy(std::size_t ellipsoid,
                              std::span<const std::size_t> selectedParticles) const {
    if (ellipsoid >= size())
        return {};
    const std::vector<std::size_t> all = members(ellipsoid);
    std::vector<std::size_t> selected;
    std::set_intersection(all.begin(), all.end(), selectedParticles.begin(),
                          selectedParticles.end(), std::back_inserter(selected));
    if (2 * selected.size() > all.size())
        return selected;
    std::vector<std::size_t> unselected;
    std::set_difference(all.begin(), all.end(), selected.begin(), selected.end(),
                        std::back_inserter(unselected));
    return unselected;
}

} // namespace coalesce::views
