#include "views/EvolutionDiagramScene.h"

#include "views/DiagramStyle.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numeric>

namespace coalesce::views {
namespace {

// The index tells items apart by this bit.
constexpr std::uint32_t kBandBit = 0x80000000u;

// A scene's viewers need a flow count per line-frame, not the full FlowCounts.
std::uint32_t countAt(const model::FlowGroups& groups, std::uint32_t track, std::size_t frame,
                      std::uint32_t model::FlowCounts::*field) {
    if (track >= groups.trackCount())
        return 0;
    const model::TrackFlows flows = groups.trackFlows(track);
    if (frame < flows.firstFrame || frame - flows.firstFrame >= flows.frames.size())
        return 0;
    return flows.at(frame).*field;
}

// Columns (frame cells [c - 0.5, c + 0.5]) that [x0, x1] touches, clamped to the frames.
std::pair<std::size_t, std::size_t> columnsOf(double x0, double x1, std::size_t frames) {
    const double last = double(frames) - 1.0;
    const double first = std::clamp(std::floor(x0 + 0.5), 0.0, last);
    return {std::size_t(first), std::size_t(std::clamp(std::floor(x1 + 0.5), first, last))};
}

// How far outside [lo, hi] the value is (0 inside).
double outside(double value, double lo, double hi) {
    return value < lo ? lo - value : (value > hi ? value - hi : 0.0);
}

} // namespace

EvolutionDiagramScene::EvolutionDiagramScene()
    : tracks_(std::make_shared<model::ClusterTracks>()),
      groups_(std::make_shared<model::FlowGroups>()) {}

EvolutionDiagramScene::EvolutionDiagramScene(Input input)
    : tracks_(input.tracks ? std::move(input.tracks) : std::make_shared<model::ClusterTracks>()),
      groups_(input.groups ? std::move(input.groups) : std::make_shared<model::FlowGroups>()),
      timesteps_(std::move(input.timesteps)), frameCount_(tracks_->frameCount()) {
    buildLines(input.layout);
    buildBands(input.shownGroups);
    buildEvents();
    if (!lines_.empty())
        bounds_ = QRectF(QPointF(-0.5, 0.0),
                         QPointF(double(frameCount_) - 0.5, std::max(input.layout.height, 1.0)));
    buildIndex();
    buildBoxes();
}

void EvolutionDiagramScene::buildLines(const model::DiagramLayout& layout) {
    lineOfTrack_.assign(tracks_->trackCount(), kNoTrack);
    for (std::uint32_t id = 0; id < tracks_->trackCount(); ++id) {
        const model::ClusterTrack track = tracks_->track(id);
        if (!layout.shows(id) || track.sizes.empty() || track.lastFrame() >= frameCount_)
            continue;
        Line line;
        line.track = id;
        line.firstFrame = std::uint32_t(track.firstFrame);
        line.frames = std::uint32_t(track.sizes.size());
        line.offset = std::uint32_t(halfThickness_.size());
        line.centre = float(layout.centre[id]);
        for (std::size_t i = 0; i < track.sizes.size(); ++i) {
            const auto half = float(model::diagramThickness(track.sizes[i]) / 2.0);
            halfThickness_.push_back(half);
            line.maxHalf = std::max(line.maxHalf, half);
            maxSize_ = std::max(maxSize_, track.sizes[i]);
            const std::size_t frame = track.firstFrame + i;
            evaporated_.push_back(countAt(*groups_, id, frame, &model::FlowCounts::evaporated));
            condensed_.push_back(countAt(*groups_, id, frame, &model::FlowCounts::condensed));
        }
        lineOfTrack_[id] = std::uint32_t(lines_.size());
        lines_.push_back(line);
    }
}

void EvolutionDiagramScene::buildBands(const std::vector<std::uint32_t>& shownGroups) {
    std::vector<std::uint32_t> shown = shownGroups;
    std::ranges::sort(shown);
    shown.erase(std::unique(shown.begin(), shown.end()), shown.end());
    bands_.reserve(shown.size());
    for (const std::uint32_t index : shown) {
        if (index >= groups_->groupCount())
            break;
        const model::FlowGroup group = groups_->group(index);
        const auto from = lineOfTrack(group.fromTrack);
        const auto to = lineOfTrack(group.toTrack);
        // A group must start and end inside its lines' spans to be drawn between them.
        if (!from || !to || group.toFrame <= group.fromFrame ||
            group.fromFrame < lines_[*from].firstFrame ||
            group.fromFrame > lines_[*from].lastFrame() || group.toFrame < lines_[*to].firstFrame ||
            group.toFrame > lines_[*to].lastFrame())
            continue;
        Band band;
        band.group = index;
        band.from = group.fromTrack;
        band.to = group.toTrack;
        band.x0 = float(group.fromFrame);
        band.y0 = lines_[*from].centre;
        band.x1 = float(group.toFrame);
        band.y1 = lines_[*to].centre;
        band.half = float(model::diagramThickness(std::uint32_t(group.count())) / 2.0);
        band.colour = DiagramStyle::pairColour(group.fromTrack, group.toTrack).rgb();
        bands_.push_back(band);
    }
}

void EvolutionDiagramScene::buildEvents() {
    const auto lineOf = [this](std::uint32_t track) -> Line* {
        const auto index = lineOfTrack(track);
        return index ? &lines_[*index] : nullptr;
    };
    const auto contains = [](std::span<const std::uint32_t> sorted, std::uint32_t track) {
        return std::ranges::binary_search(sorted, track);
    };
    for (const model::TrackEvent& event : tracks_->events()) {
        switch (event.kind) {
        case model::TrackEventKind::Birth:
            for (const std::uint32_t track : event.to)
                if (Line* line = lineOf(track))
                    line->start = LineEnd::Vapour;
            break;
        case model::TrackEventKind::Death:
            for (const std::uint32_t track : event.from)
                if (Line* line = lineOf(track))
                    line->end = LineEnd::Vapour;
            break;
        case model::TrackEventKind::Merge:
            for (const std::uint32_t into : event.to) {
                Line* merged = lineOf(into);
                for (const std::uint32_t track : event.from) {
                    if (track == into)
                        continue;
                    if (Line* line = lineOf(track)) {
                        line->end = LineEnd::Track;
                        line->endPartner = into;
                    }
                    if (merged)
                        ++merged->merges;
                }
                if (merged && !contains(event.from, into) && !event.from.empty()) {
                    merged->start = LineEnd::Track;
                    merged->startPartner = event.from.front();
                }
                if (merged && event.frame <= merged->lastFrame())
                    marks_.push_back(
                        {Mark::Kind::Merge, *lineOfTrack(into), std::uint32_t(event.frame)});
            }
            break;
        case model::TrackEventKind::Split:
            for (const std::uint32_t parent : event.from) {
                Line* split = lineOf(parent);
                for (const std::uint32_t track : event.to) {
                    if (track == parent)
                        continue;
                    if (Line* line = lineOf(track)) {
                        line->start = LineEnd::Track;
                        line->startPartner = parent;
                    }
                    if (split)
                        ++split->splits;
                }
                if (split && !contains(event.to, parent) && !event.to.empty()) {
                    split->end = LineEnd::Track;
                    split->endPartner = event.to.front();
                }
                if (split && event.frame >= 1 && event.frame - 1 >= split->firstFrame)
                    marks_.push_back(
                        {Mark::Kind::Split, *lineOfTrack(parent), std::uint32_t(event.frame - 1)});
            }
            break;
        case model::TrackEventKind::Continuation:
            break;
        }
    }
}

void EvolutionDiagramScene::buildIndex() {
    if (lines_.empty())
        return;
    const double margin = 1.0 + double(maxSize_ > 0 ? model::diagramThickness(maxSize_) : 1.0);
    DiagramSpatialIndex::Builder builder(frameCount_, bounds_.top() - margin,
                                         bounds_.bottom() + margin);
    for (std::uint32_t i = 0; i < lines_.size(); ++i) {
        const Line& line = lines_[i];
        for (std::uint32_t frame = line.firstFrame; frame <= line.lastFrame(); ++frame) {
            const double half = maxHalfThicknessOver(line, frame - 0.5, frame + 0.5);
            builder.add(i, frame, line.centre - half, line.centre + half);
        }
    }
    for (std::uint32_t i = 0; i < bands_.size(); ++i) {
        const Band& band = bands_[i];
        const auto [first, last] = columnsOf(band.x0, band.x1, frameCount_);
        for (std::size_t column = first; column <= last; ++column) {
            const double a = bandCentreAt(band, std::max<double>(band.x0, column - 0.5));
            const double b = bandCentreAt(band, std::min<double>(band.x1, column + 0.5));
            builder.add(i | kBandBit, column, std::min(a, b) - band.half,
                        std::max(a, b) + band.half);
        }
    }
    index_ = std::move(builder).build();
}

void EvolutionDiagramScene::buildBoxes() {
    // Rounded outwards: a box never misses a view its item meets.
    const auto down = [](double v) { return std::nextafter(float(v), -HUGE_VALF); };
    const auto up = [](double v) { return std::nextafter(float(v), HUGE_VALF); };
    const auto box = [&](const QRectF& r) {
        return Box{down(r.left()), down(r.top()), up(r.right()), up(r.bottom())};
    };
    lineBoxes_.reserve(lines_.size());
    for (const Line& line : lines_)
        lineBoxes_.push_back(box(boundingBox(line)));
    bandBoxes_.reserve(bands_.size());
    for (const Band& band : bands_) {
        bandBoxes_.push_back(box(boundingBox(band)));
        maxBandHalf_ = std::max(maxBandHalf_, double(band.half));
    }
}

double EvolutionDiagramScene::halfThicknessAt(const Line& line, double x) const {
    const double f = std::clamp(x, double(line.firstFrame), double(line.lastFrame()));
    const auto below = std::uint32_t(std::floor(f));
    const double t = f - below;
    const double a = halfThickness(line, below);
    return t <= 0.0 || below >= line.lastFrame() ? a : a + (halfThickness(line, below + 1) - a) * t;
}

double EvolutionDiagramScene::maxHalfThicknessOver(const Line& line, double x0, double x1) const {
    // Linear between frame centres: the maximum is at an end of [x0, x1] or a centre inside.
    double most = std::max(halfThicknessAt(line, x0), halfThicknessAt(line, x1));
    const double first = std::max(std::ceil(x0), double(line.firstFrame));
    const double last = std::min(std::floor(x1), double(line.lastFrame()));
    for (double f = first; f <= last; f += 1.0)
        most = std::max(most, double(halfThickness(line, std::size_t(f))));
    return most;
}

std::uint32_t EvolutionDiagramScene::sizeAt(const Line& line, std::size_t frame) const {
    const model::ClusterTrack track = tracks_->track(line.track);
    return track.existsAt(frame) ? track.sizeAt(frame) : 0;
}

double EvolutionDiagramScene::bandCentreAt(const Band& band, double x) {
    const double length = double(band.x1) - band.x0;
    const double u = length > 0.0 ? std::clamp((x - band.x0) / length, 0.0, 1.0) : 0.0;
    return band.y0 + (double(band.y1) - band.y0) * bandShape(u);
}

std::optional<std::uint32_t> EvolutionDiagramScene::lineOfTrack(std::uint32_t track) const {
    if (track >= lineOfTrack_.size() || lineOfTrack_[track] == kNoTrack)
        return std::nullopt;
    return lineOfTrack_[track];
}

std::optional<std::uint32_t> EvolutionDiagramScene::bandOfGroup(std::uint32_t group) const {
    const auto found = std::ranges::lower_bound(bands_, group, {}, &Band::group);
    if (found == bands_.end() || found->group != group)
        return std::nullopt;
    return std::uint32_t(found - bands_.begin());
}

QRectF EvolutionDiagramScene::boundingBox(const Line& line) const {
    return QRectF(QPointF(line.left(), line.centre - line.maxHalf),
                  QPointF(line.right(), line.centre + line.maxHalf));
}

QRectF EvolutionDiagramScene::boundingBox(const Band& band) const {
    return QRectF(QPointF(band.x0, std::min(band.y0, band.y1) - band.half),
                  QPointF(band.x1, std::max(band.y0, band.y1) + band.half));
}

template <typename Visit>
void EvolutionDiagramScene::candidates(const QRectF& box, Visit&& visit) const {
    if (lines_.empty() || box.right() < bounds_.left() || box.left() > bounds_.right())
        return;
    const auto [first, last] = columnsOf(box.left(), box.right(), frameCount_);
    index_.query(first, last, box.top(), box.bottom(), [&](std::uint32_t item) {
        visit(item & kBandBit ? Item{ItemKind::Band, item & ~kBandBit}
                              : Item{ItemKind::Line, item});
    });
}

std::optional<EvolutionDiagramScene::Item> EvolutionDiagramScene::hitTest(QPointF at,
                                                                          QSizeF tolerance) const {
    const double tx = std::max(tolerance.width(), 0.0);
    const double ty = std::max(tolerance.height(), 1e-9);
    // Draw order: bands first (by index), lines over them (by index).
    const auto above = [](const Item& a, const Item& b) {
        return a.kind != b.kind ? a.kind == ItemKind::Line : a.index > b.index;
    };
    // The items that meet the pick box shrunk to `r` of the tolerance: the topmost one that
    // contains the point (insideOnly), or the nearest one (distance in tolerances).
    const auto scan = [&](double r, bool insideOnly) {
        const double rx = r * tx, ry = r * ty;
        std::optional<Item> best;
        double bestDistance = std::numeric_limits<double>::infinity();
        const auto consider = [&](const Item& item, double dx, double dy, bool isInside) {
            if (dx > rx || dy > ry || (insideOnly && !isInside))
                return;
            const double distance = insideOnly ? 0.0 : std::max(tx > 0 ? dx / tx : 0.0, dy / ty);
            if (!best || distance < bestDistance ||
                (distance == bestDistance && above(item, *best))) {
                best = item;
                bestDistance = distance;
            }
        };
        candidates(QRectF(at.x() - rx, at.y() - ry, 2 * rx, 2 * ry), [&](const Item& item) {
            if (item.kind == ItemKind::Line) {
                const Line& line = lines_[item.index];
                const double dx = outside(at.x(), line.left(), line.right());
                const double half = halfThicknessAt(line, at.x());
                const double dy = std::max(0.0, std::abs(at.y() - line.centre) - half);
                consider(item, dx, dy, dx == 0.0 && dy == 0.0);
                return;
            }
            const Band& band = bands_[item.index];
            const double dx = outside(at.x(), band.x0, band.x1);
            // Within the box's x range the centre runs monotonically between these two.
            const double a = bandCentreAt(band, std::max<double>(band.x0, at.x() - rx));
            const double b = bandCentreAt(band, std::min<double>(band.x1, at.x() + rx));
            const double dy =
                outside(at.y(), std::min(a, b) - band.half, std::max(a, b) + band.half);
            consider(item, dx, dy,
                     dx == 0.0 && std::abs(at.y() - bandCentreAt(band, at.x())) <= band.half);
        });
        return best;
    };
    if (const auto hit = scan(0.0, true))
        return hit;
    // Growing boxes: the first that meets an item holds the nearest, and in a dense region a
    // small box has far fewer candidates than the whole pick radius.
    for (const double r : {1.0 / 16.0, 1.0 / 4.0, 1.0})
        if (const auto hit = scan(r, false))
            return hit;
    return std::nullopt;
}

std::vector<std::uint32_t> EvolutionDiagramScene::tracksIn(const QRectF& rect) const {
    const QRectF box = rect.normalized();
    std::vector<std::uint32_t> found;
    candidates(box, [&](const Item& item) {
        if (item.kind != ItemKind::Line)
            return;
        const Line& line = lines_[item.index];
        const double x0 = std::max(box.left(), line.left());
        const double x1 = std::min(box.right(), line.right());
        if (x0 > x1)
            return;
        const double half = maxHalfThicknessOver(line, x0, x1);
        if (line.centre + half >= box.top() && line.centre - half <= box.bottom())
            found.push_back(line.track);
    });
    std::ranges::sort(found);
    found.erase(std::unique(found.begin(), found.end()), found.end());
    return found;
}

EvolutionDiagramScene::Visible EvolutionDiagramScene::itemsIn(const QRectF& rect) const {
    const QRectF box = rect.normalized();
    Visible visible;
    // All of the diagram in view (fitted): everything, without a test.
    if (box.contains(bounds_) && !bounds_.isEmpty()) {
        visible.lines.resize(lines_.size());
        std::iota(visible.lines.begin(), visible.lines.end(), 0u);
        visible.bands.resize(bands_.size());
        std::iota(visible.bands.begin(), visible.bands.end(), 0u);
        return visible;
    }
    const Box view{float(box.left()), float(box.top()), float(box.right()), float(box.bottom())};
    const auto meets = [&view](const Box& item) {
        return item.right >= view.left && item.left <= view.right && item.bottom >= view.top &&
               item.top <= view.bottom;
    };
    // Most of the diagram in view: a pass over the boxes beats gathering index candidates.
    const QRectF shown = box.intersected(bounds_);
    if (shown.width() * shown.height() > 0.25 * bounds_.width() * bounds_.height()) {
        for (std::uint32_t i = 0; i < lineBoxes_.size(); ++i)
            if (meets(lineBoxes_[i]))
                visible.lines.push_back(i);
        for (std::uint32_t i = 0; i < bandBoxes_.size(); ++i)
            if (meets(bandBoxes_[i]))
                visible.bands.push_back(i);
        return visible;
    }
    // The index's buckets are coarser than the items: candidates still need the box test.
    // An item comes once per column it spans: bits, read out in order, drop the repeats.
    std::vector<std::uint64_t> lineBits((lines_.size() + 63) / 64);
    std::vector<std::uint64_t> bandBits((bands_.size() + 63) / 64);
    candidates(box, [&](const Item& item) {
        const bool isLine = item.kind == ItemKind::Line;
        if (meets(isLine ? lineBoxes_[item.index] : bandBoxes_[item.index]))
            (isLine ? lineBits : bandBits)[item.index / 64] |= std::uint64_t(1)
                                                               << (item.index % 64);
    });
    const auto readOut = [](const std::vector<std::uint64_t>& bits,
                            std::vector<std::uint32_t>& out) {
        for (std::size_t word = 0; word < bits.size(); ++word)
            for (std::uint64_t w = bits[word]; w != 0; w &= w - 1)
                out.push_back(std::uint32_t(word * 64 + std::size_t(std::countr_zero(w))));
    };
    readOut(lineBits, visible.lines);
    readOut(bandBits, visible.bands);
    return visible;
}

} // namespace coalesce::views
