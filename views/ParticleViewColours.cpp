// ParticleView's colours: per particle by type, through a colour map or by cluster / track
// category with the vapour style, the legend's swatches, and the cluster ellipsoids that
// stand for their clusters' particles, in their category or tendency colours (see
// ParticleView.h). The rest of the class is in
// ParticleView.cpp and ParticleViewInput.cpp.
#include "views/ClusterEllipsoids.h"
#include "views/ColourLegend.h"
#include "views/ParticleView.h"
#include "views/render/InstancedGlyphs.h"

#include <QColor>
#include <algorithm>
#include <cmath>

namespace coalesce::views {
namespace {

constexpr float kDimmedGloss = 0.15f; // dimmed vapour must not catch the eye with highlights

// `gloss` goes to the alpha byte: the sphere shader scales its specular highlight by it.
std::uint32_t packColour(const glm::vec3& c, float gloss = 1.0f) {
    return render::packRgba8(c, gloss);
}

} // namespace

void ParticleView::rebuildColours() {
    packedColours_.clear();
    std::optional<ValueRange> range;
    std::vector<bool> hidden;
    shownClusterCount_.reset();
    std::optional<std::vector<std::uint32_t>> categories;
    if (frame_ && clusterRun_ && colouring_.usesClusters())
        categories = colouring_.categories(*frame_, *clusterRun_);
    if (!frame_)
        legend_->clear();
    else if (categories)
        hidden = colourByCategories(*categories);
    else if (!colouring_.usesColourMap())
        colourByType(); // also the fallback of cluster colourings without labels
    else
        range = colourByMap();
    rebuildClusterEllipsoids(categories, hidden);
    renderer_.invalidate(SceneRenderer::Arrows); // arrows have their particles' colours
    if (hidden != hidden_) {
        hidden_ = std::move(hidden);
        renderer_.invalidate(SceneRenderer::Geometry);
    }
    if (range != colourRange_) {
        colourRange_ = range;
        Q_EMIT colourRangeChanged();
    }
}

void ParticleView::rebuildClusterEllipsoids(
    const std::optional<std::vector<std::uint32_t>>& categories, std::vector<bool>& hidden) {
    clusterGlyphs_ = {};
    renderer_.invalidate(SceneRenderer::ClusterEllipsoids | SceneRenderer::Halo);
    if (hovered_ && hovered_->kind == Glyph::Kind::ClusterEllipsoid)
        hovered_.reset(); // an index of the old glyphs
    if (!settings_.clusterEllipsoids || !categories)
        return;
    auto glyphs = clusterEllipsoids(*frame_, *clusterRun_, colouring_, dataOffset_, maxRadius_,
                                    tendencyShown() ? std::optional(TendencyColours::of(settings_))
                                                    : std::nullopt);
    if (!glyphs)
        return;
    clusterGlyphs_ = ShownClusterGlyphs(std::move(*glyphs), *categories);
    // The ellipsoids stand for their clusters' particles.
    hidden.resize(drawnCount(), false);
    for (std::size_t i = 0; i < hidden.size(); ++i)
        if (clusterGlyphs_.isMember(i))
            hidden[i] = true;
}

void ParticleView::colourByType() {
    const auto types = frameTypes();
    std::vector<std::uint32_t> typeColour(types.size());
    std::vector<ColourLegend::Swatch> swatches;
    for (std::size_t i = 0; i < types.size(); ++i) {
        typeColour[i] = packColour(types[i].colour);
        const glm::vec3 c = types[i].colour;
        swatches.push_back(
            {QString::fromStdString(types[i].name), QColor::fromRgbF(c.r, c.g, c.b)});
    }
    const std::uint32_t fallback = packColour(ColourMap::noDataColour());
    packedColours_.resize(drawnCount());
    for (std::size_t i = 0; i < packedColours_.size(); ++i) {
        const std::uint32_t type = frame_->typeIndices[i];
        packedColours_[i] = type < typeColour.size() ? typeColour[type] : fallback;
    }
    legend_->showSwatches(std::move(swatches), QStringLiteral("type"));
}

std::optional<ValueRange> ParticleView::colourByMap() {
    const std::vector<float> values = colouring_.values(*frame_);
    const QString title = QString::fromStdString(colouring_.label());
    const std::optional<ValueRange> range = colouring_.effectiveRange(values);
    const ValueRange applied = range.value_or(ValueRange{});
    packedColours_.resize(drawnCount());
    for (std::size_t i = 0; i < packedColours_.size(); ++i)
        packedColours_[i] = packColour(i < values.size() ? colouring_.map.map(values[i], applied)
                                                         : ColourMap::noDataColour());
    if (range) {
        legend_->showColourBar(colouring_.map, *range, title);
    } else {
        const glm::vec3 c = ColourMap::noDataColour();
        legend_->showSwatches({{QStringLiteral("no data"), QColor::fromRgbF(c.r, c.g, c.b)}},
                              title);
    }
    return range;
}

std::vector<bool> ParticleView::colourByCategories(const std::vector<std::uint32_t>& categories) {
    const VapourStyle style = colouring_.vapour;
    const glm::vec3 background(background_.redF(), background_.greenF(), background_.blueF());
    const glm::vec3 vapourColour = style == VapourStyle::Dim
                                       ? Colouring::dimmed(Colouring::vapourColour(), background)
                                       : Colouring::vapourColour();
    const std::uint32_t vapourPacked =
        packColour(vapourColour, style == VapourStyle::Dim ? kDimmedGloss : 1.0f);

    // Categories are dense (cluster numbers 1..K, track IDs + 1): one slot per category.
    const std::size_t n = drawnCount();
    const std::uint32_t top =
        categories.empty() ? 0 : *std::max_element(categories.begin(), categories.end());
    std::vector<std::uint32_t> sizes(std::size_t(top) + 1, 0);
    std::vector<std::uint32_t> colourOf(std::size_t(top) + 1, 0); // 0: not computed yet
    std::vector<bool> hidden(style == VapourStyle::Hide ? n : 0, false);
    packedColours_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t category = i < categories.size() ? categories[i] : 0;
        ++sizes[category];
        if (category == 0) {
            packedColours_[i] = vapourPacked;
            if (!hidden.empty())
                hidden[i] = true;
            continue;
        }
        if (colourOf[category] == 0) // a packed colour has alpha 255, never 0
            colourOf[category] = packColour(Colouring::categoryColour(category));
        packedColours_[i] = colourOf[category];
    }

    // Legend: the vapour, then the clusters largest first (the legend summarises the tail).
    std::vector<std::uint32_t> shown;
    for (std::uint32_t c = 1; c <= top; ++c)
        if (sizes[c] > 0)
            shown.push_back(c);
    std::stable_sort(shown.begin(), shown.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return sizes[a] > sizes[b]; });
    shownClusterCount_ = shown.size();
    const auto toQColor = [](const glm::vec3& c) { return QColor::fromRgbF(c.r, c.g, c.b); };
    std::vector<ColourLegend::Swatch> swatches;
    if (style != VapourStyle::Hide && sizes[0] > 0)
        swatches.push_back({tr("vapour · %1").arg(sizes[0]), toQColor(vapourColour)});
    const QString count = shown.size() == 1 ? tr("1 cluster") : tr("%1 clusters").arg(shown.size());
    if (tendencyShown()) {
        // The ellipsoids blend between these; the legend names the ends and the middle.
        const int percent = int(std::lround(100.0 * kSaturatingGrowthRate));
        swatches.push_back(
            {tr("growing · +%1 % a frame").arg(percent), toQColor(settings_.growingColour)});
        swatches.push_back({tr("steady or born"), toQColor(settings_.steadyColour)});
        swatches.push_back(
            {tr("decaying · −%1 % a frame").arg(percent), toQColor(settings_.decayingColour)});
        legend_->showSwatches(std::move(swatches), tr("tendency · %1").arg(count));
        return hidden;
    }
    const bool byTrack = colouring_.source == Colouring::Source::Track;
    for (const std::uint32_t c : shown)
        swatches.push_back({(byTrack ? tr("track %1 · %2") : tr("cluster %1 · %2"))
                                .arg(byTrack ? c - 1 : c)
                                .arg(sizes[c]),
                            toQColor(Colouring::categoryColour(c))});
    legend_->showSwatches(
        std::move(swatches),
        QStringLiteral("%1 · %2").arg(QString::fromStdString(colouring_.label()), count));
    return hidden;
}

} // namespace coalesce::views
