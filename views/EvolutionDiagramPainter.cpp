#include "views/EvolutionDiagramPainter.h"

#include "views/DiagramRasteriser.h"
#include "views/DiagramStyle.h"

#include <QPainter>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace coalesce::views {
namespace {

using Scene = EvolutionDiagramScene;

// Paths are never thinner than a pixel; selected ones at least two.
constexpr double kMinHalfPixels = 0.5;
constexpr double kMinSelectedHalfPixels = 1.0;

QColor withAlpha(QColor colour, double alpha) {
    colour.setAlphaF(float(alpha));
    return colour;
}

} // namespace

DiagramDetail DiagramDetail::choose(const EvolutionDiagramScene& scene,
                                    const DiagramTransform& transform,
                                    const EvolutionDiagramScene::Visible& visible,
                                    const Limits& limits) {
    const double sx = transform.scaleX(), sy = transform.scaleY();
    const double width = transform.plot.width(), height = transform.plot.height();
    DiagramDetail detail;
    detail.bandPaths = visible.bands.size() <= limits.bandPaths;
    // The thick lines all count (the threshold picks among them); the work of thin items is
    // estimated from a sample of every `step`-th one when there are many.
    std::vector<double> thick;
    const auto stepFor = [](std::size_t n) { return std::max<std::size_t>(1, n / 65536); };
    double lineWork = 0.0, bandWork = 0.0; // pixels the thin items would touch
    const std::size_t lineStep = stepFor(visible.lines.size());
    for (std::size_t k = 0; k < visible.lines.size(); ++k) {
        const Scene::Line& line = scene.lines()[visible.lines[k]];
        if (const double t = 2.0 * line.maxHalf * sy; t >= 1.0)
            thick.push_back(t);
        else if (k % lineStep == 0)
            lineWork += double(lineStep) * std::min(line.frames * sx, width);
    }
    const std::size_t bandStep = stepFor(visible.bands.size());
    if (!detail.bandPaths)
        for (std::size_t k = 0; k < visible.bands.size(); k += bandStep) {
            const Scene::Band& band = scene.bands()[visible.bands[k]];
            if (EvolutionDiagramPainter::bandPixels(band, transform) < 1.0)
                bandWork += double(bandStep) * (std::min((band.x1 - band.x0) * sx, width) +
                                                std::min(std::abs(band.y1 - band.y0) * sy, height));
        }
    if (thick.size() > limits.linePaths) {
        // The linePaths-th thickest; ties with it may add a few paths.
        const auto nth = thick.begin() + std::ptrdiff_t(limits.linePaths);
        std::nth_element(thick.begin(), nth, thick.end(), std::greater<>());
        detail.linePathPixels = std::nextafter(*nth, std::numeric_limits<double>::infinity());
    }
    if (limits.rasterPixels > 0) {
        const auto stride = [&](double work) {
            return std::uint32_t(std::max(1.0, std::ceil(work / double(limits.rasterPixels))));
        };
        detail.lineStride = stride(lineWork);
        detail.bandStride = stride(bandWork);
    }
    return detail;
}

double EvolutionDiagramPainter::bandPixels(const Scene::Band& band,
                                           const DiagramTransform& transform) {
    // s'(u) peaks at 1.5: the steepest slope is 1.5 Δy / Δx on screen.
    const double dx = (band.x1 - band.x0) * transform.scaleX();
    const double dy = (band.y1 - band.y0) * transform.scaleY();
    const double slope = dx > 0.0 ? 1.5 * dy / dx : 0.0;
    return 2.0 * band.half * transform.scaleY() / std::sqrt(1.0 + slope * slope);
}

EvolutionDiagramPainter::EvolutionDiagramPainter(const EvolutionDiagramScene& scene,
                                                 const DiagramTransform& transform,
                                                 const DiagramHighlight& highlight)
    : scene_(scene), transform_(transform), highlight_(highlight) {}

double EvolutionDiagramPainter::linePixels(const Scene::Line& line) const {
    return 2.0 * line.maxHalf * transform_.scaleY();
}

QPainterPath EvolutionDiagramPainter::linePath(const Scene::Line& line, double centre,
                                               double minHalfPixels) const {
    const double cy = transform_.pixelY(centre);
    const auto half = [&](std::uint32_t frame) {
        return std::max(double(scene_.halfThickness(line, frame)) * transform_.scaleY(),
                        minHalfPixels);
    };
    // Only the frames in view (and one beyond each side): a line across a deep zoom would
    // otherwise be a path tens of thousands of pixels long.
    const std::uint32_t first = std::max<std::uint32_t>(
        line.firstFrame,
        std::uint32_t(std::max(0.0, std::floor(transform_.viewport.firstFrame) - 1.0)));
    const std::uint32_t last = std::min<std::uint32_t>(
        line.lastFrame(),
        std::uint32_t(std::max(0.0, std::ceil(transform_.viewport.lastFrame) + 1.0)));
    if (first > last)
        return {};
    const bool startsHere = first == line.firstFrame, endsHere = last == line.lastFrame();
    const double left = transform_.pixelX(startsHere ? line.left() : double(first));
    const double right = transform_.pixelX(endsHere ? line.right() : double(last));
    const double halfFrame = 0.5 * transform_.scaleX();
    const double h0 = half(first), h1 = half(last);
    // Round ends meet the vapour: half ellipses within the line's end half-frames.
    const double r0 =
        startsHere && line.start == Scene::LineEnd::Vapour ? std::min(h0, halfFrame) : 0.0;
    const double r1 =
        endsHere && line.end == Scene::LineEnd::Vapour ? std::min(h1, halfFrame) : 0.0;
    QPainterPath path;
    path.moveTo(left + r0, cy - h0);
    for (std::uint32_t f = first; f <= last; ++f)
        path.lineTo(transform_.pixelX(f), cy - half(f));
    if (r1 > 0.0) {
        path.lineTo(right - r1, cy - h1);
        path.arcTo(QRectF(right - 2 * r1, cy - h1, 2 * r1, 2 * h1), 90.0, -180.0);
    } else {
        path.lineTo(right, cy - h1);
        path.lineTo(right, cy + h1);
    }
    for (std::uint32_t f = last + 1; f-- > first;)
        path.lineTo(transform_.pixelX(f), cy + half(f));
    if (r0 > 0.0) {
        path.lineTo(left + r0, cy + h0);
        path.arcTo(QRectF(left, cy - h0, 2 * r0, 2 * h0), 270.0, -180.0);
    } else {
        path.lineTo(left, cy + h0);
    }
    path.closeSubpath();
    return path;
}

QPainterPath EvolutionDiagramPainter::bandPath(const Scene::Band& band,
                                               double minHalfPixels) const {
    const double x0 = transform_.pixelX(band.x0), x1 = transform_.pixelX(band.x1);
    const double y0 = transform_.pixelY(band.y0), y1 = transform_.pixelY(band.y1);
    const double h = std::max(band.half * transform_.scaleY(), minHalfPixels);
    // Only the part of the curve in view (with a pixel to spare): a band between lines
    // thousands of pixels apart would otherwise be a path that tall. The centre is monotone in
    // u, so the part is one interval [ua, ub], found by inverting s(u) = 3u² − 2u³.
    const QRectF view = transform_.plot.adjusted(-2.0 - h, -2.0 - h, 2.0 + h, 2.0 + h);
    double ua = std::clamp((view.left() - x0) / (x1 - x0), 0.0, 1.0);
    double ub = std::clamp((view.right() - x0) / (x1 - x0), 0.0, 1.0);
    if (y1 != y0) {
        const auto inverse = [&](double y) {
            const double c = std::clamp((y - y0) / (y1 - y0), 0.0, 1.0);
            return 0.5 - std::sin(std::asin(1.0 - 2.0 * c) / 3.0);
        };
        const double ua2 = inverse(y1 > y0 ? view.top() : view.bottom());
        const double ub2 = inverse(y1 > y0 ? view.bottom() : view.top());
        ua = std::max(ua, ua2);
        ub = std::min(ub, ub2);
    }
    if (ua >= ub)
        return {};
    // The sub-curve over [ua, ub] is again a cubic Bézier (Hermite form: ends and slopes); x
    // runs linearly in u, so control points at a third and two thirds of the way keep the
    // centre exactly Scene::bandCentreAt.
    const double dy = y1 - y0, du = ub - ua;
    const auto y = [&](double u) { return y0 + dy * Scene::bandShape(u); };
    const auto slope = [&](double u) { return dy * 6.0 * u * (1.0 - u); };
    const double xa = x0 + (x1 - x0) * ua, xb = x0 + (x1 - x0) * ub;
    const double ca = xa + (xb - xa) / 3.0, cb = xa + 2.0 * (xb - xa) / 3.0;
    const double ya = y(ua), yb = y(ub);
    const double yca = ya + du / 3.0 * slope(ua), ycb = yb - du / 3.0 * slope(ub);
    QPainterPath path;
    path.moveTo(xa, ya - h);
    path.cubicTo(ca, yca - h, cb, ycb - h, xb, yb - h);
    path.lineTo(xb, yb + h);
    path.cubicTo(cb, ycb + h, ca, yca + h, xa, ya + h);
    path.closeSubpath();
    return path;
}

DiagramItemCount EvolutionDiagramPainter::paintItems(QPainter& painter, const QRect& region,
                                                     const DiagramDetail& detail,
                                                     const Scene::Visible* visibleItems) const {
    const QRect area = region & transform_.plot.toAlignedRect();
    if (area.isEmpty() || scene_.lines().empty())
        return {};
    const QRectF view = transform_.toDiagram(QRectF(area));
    const Scene::Visible looked = visibleItems ? Scene::Visible{} : scene_.itemsIn(view);
    const Scene::Visible& visible = visibleItems ? *visibleItems : looked;
    painter.save();
    painter.setClipRect(area, Qt::IntersectClip);
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setPen(Qt::NoPen);

    const bool groupsSelected = !highlight_.selectedGroups.empty();
    const bool tracksSelected = highlight_.tracksSelected();
    const auto bandSelected = [&](const Scene::Band& band) {
        return groupsSelected && highlight_.isGroupSelected(band.group);
    };
    const auto lineSelected = [&](const Scene::Line& line) {
        return tracksSelected && highlight_.isSelected(line.track);
    };
    // When even the thickest item is thinner than a pixel, one not kept needs no look.
    const double sy = transform_.scaleY();
    const bool allBandsThin = 2.0 * scene_.maxBandHalf() * sy < 1.0;
    const bool allLinesThin = 2.0 * scene_.maxLineHalf() * sy < 1.0;
    // One in `stride` of the items thinner than a pixel, always the same ones (by index, so
    // that strips painted while panning match).
    const auto kept = [](std::uint32_t index, std::uint32_t stride) { return index % stride == 0; };
    // Calls add(i) for the visible items of `list` that `thinOnly` may drop when not kept:
    // when all are thin and all are in view, only every stride-th is looked at.
    const auto eachKept = [&](const std::vector<std::uint32_t>& list, std::size_t total,
                              std::uint32_t stride, bool allThin, bool anySelected,
                              const auto& add) {
        if (allThin && !anySelected && list.size() == total) {
            for (std::uint32_t i = 0; i < total; i += stride)
                add(i, true);
            return;
        }
        for (const std::uint32_t i : list)
            add(i, kept(i, stride));
    };

    // Everything that is no path in one image, under the paths.
    DiagramRasteriser raster(area);
    if (!detail.bandPaths)
        eachKept(visible.bands, scene_.bands().size(), detail.bandStride, allBandsThin,
                 groupsSelected, [&](std::uint32_t i, bool keep) {
                     if (!keep && allBandsThin)
                         return;
                     const Scene::Band& band = scene_.bands()[i];
                     const bool thin = allBandsThin || bandPixels(band, transform_) < 1.0;
                     if ((!thin || keep) && !bandSelected(band))
                         raster.addBand(band, transform_, band.colour,
                                        DiagramStyle::kBandOpacity *
                                            (thin ? detail.bandStride : 1));
                 });
    eachKept(visible.lines, scene_.lines().size(), detail.lineStride, allLinesThin, tracksSelected,
             [&](std::uint32_t i, bool keep) {
                 if (!keep && allLinesThin)
                     return;
                 const Scene::Line& line = scene_.lines()[i];
                 const double pixels = linePixels(line);
                 const bool thin = pixels < 1.0;
                 if ((!thin || keep) && pixels < detail.linePathPixels && !lineSelected(line))
                     raster.addLine(scene_, line, transform_, thin ? detail.lineStride : 1);
             });
    if (!raster.isEmpty())
        painter.drawImage(area.topLeft(), raster.image());

    const auto paintBand = [&](const Scene::Band& band, bool selected) {
        painter.setBrush(selected ? withAlpha(DiagramStyle::kSelected, 0.8)
                                  : withAlpha(QColor(band.colour), DiagramStyle::kBandOpacity));
        painter.drawPath(bandPath(band, selected ? kMinSelectedHalfPixels : kMinHalfPixels));
    };
    if (detail.bandPaths)
        for (const std::uint32_t i : visible.bands)
            if (!bandSelected(scene_.bands()[i]))
                paintBand(scene_.bands()[i], false);
    if (groupsSelected)
        for (const std::uint32_t i : visible.bands)
            if (bandSelected(scene_.bands()[i]))
                paintBand(scene_.bands()[i], true);
    // Lines another run's selection shares: a soft red shade behind them.
    if (!highlight_.overlap.empty())
        for (const std::uint32_t i : visible.lines) {
            const Scene::Line& line = scene_.lines()[i];
            if (const float share = highlight_.overlapOf(line.track); share > 0.0f)
                painter.fillRect(
                    transform_.toPixel(scene_.boundingBox(line)).adjusted(-1, -3, 1, 3),
                    withAlpha(DiagramStyle::kOverlap, 0.15 + 0.45 * share));
        }
    const auto paintLine = [&](const Scene::Line& line, bool selected) {
        painter.setBrush(selected ? DiagramStyle::kSelected : DiagramStyle::kLine);
        painter.drawPath(
            linePath(line, line.centre, selected ? kMinSelectedHalfPixels : kMinHalfPixels));
    };
    if (2.0 * scene_.maxLineHalf() * sy >= detail.linePathPixels)
        for (const std::uint32_t i : visible.lines) {
            const Scene::Line& line = scene_.lines()[i];
            if (linePixels(line) >= detail.linePathPixels && !lineSelected(line))
                paintLine(line, false);
        }
    if (tracksSelected)
        for (const std::uint32_t i : visible.lines)
            if (lineSelected(scene_.lines()[i]))
                paintLine(scene_.lines()[i], true);

    if (transform_.scaleX() >= DiagramDetail::kMarkFramePixels)
        paintMarks(painter, view);
    if (transform_.scaleX() >= DiagramDetail::kTickFramePixels)
        for (const std::uint32_t i : visible.lines)
            if (linePixels(scene_.lines()[i]) >= 1.5)
                paintVapourTicks(painter, scene_.lines()[i], view);
    if (transform_.scaleY() >= DiagramDetail::kLabelUnitPixels &&
        transform_.scaleX() >= DiagramDetail::kMarkFramePixels)
        for (const std::uint32_t i : visible.lines)
            paintLabel(painter, scene_.lines()[i]);
    painter.restore();
    return {visible.lines.size(), visible.bands.size()};
}

void EvolutionDiagramPainter::paintMarks(QPainter& painter, const QRectF& view) const {
    painter.setPen(QPen(DiagramStyle::kLine, 1.2));
    painter.setBrush(DiagramStyle::kMark);
    for (const Scene::Mark& mark : scene_.marks()) {
        const Scene::Line& line = scene_.lines()[mark.line];
        if (!view.contains(QPointF(mark.frame, line.centre)))
            continue;
        const double h = scene_.halfThickness(line, mark.frame) * transform_.scaleY();
        const double r = std::clamp(0.6 * h, 2.0, 4.0);
        const QPointF at = transform_.toPixel(QPointF(mark.frame, line.centre));
        if (mark.kind == Scene::Mark::Kind::Merge)
            painter.drawEllipse(at, r, r);
        else
            painter.drawRect(QRectF(at.x() - r, at.y() - r, 2 * r, 2 * r));
    }
    painter.setPen(Qt::NoPen);
}

void EvolutionDiagramPainter::paintVapourTicks(QPainter& painter, const Scene::Line& line,
                                               const QRectF& view) const {
    const auto first = std::uint32_t(std::max(double(line.firstFrame), std::floor(view.left())));
    const auto last = std::uint32_t(std::min(double(line.lastFrame()), std::ceil(view.right())));
    const double sy = transform_.scaleY();
    const auto length = [&](std::uint32_t count) {
        return std::clamp(model::diagramThickness(count) * sy, 3.0, 14.0);
    };
    for (std::uint32_t f = first; f <= last; ++f) {
        // Evaporation leaves upwards towards the next frame; condensation arrives from below.
        if (const std::uint32_t out = scene_.evaporated(line, f); out > 0) {
            const double x = f + 0.2;
            const double y = transform_.pixelY(line.centre - scene_.halfThicknessAt(line, x));
            painter.setPen(QPen(DiagramStyle::kEvaporation, 1.3, Qt::SolidLine, Qt::RoundCap));
            painter.drawLine(QPointF(transform_.pixelX(x), y),
                             QPointF(transform_.pixelX(f + 0.42), y - length(out)));
        }
        if (const std::uint32_t in = scene_.condensed(line, f); in > 0) {
            const double x = f - 0.2;
            const double y = transform_.pixelY(line.centre + scene_.halfThicknessAt(line, x));
            painter.setPen(QPen(DiagramStyle::kCondensation, 1.3, Qt::SolidLine, Qt::RoundCap));
            painter.drawLine(QPointF(transform_.pixelX(f - 0.42), y + length(in)),
                             QPointF(transform_.pixelX(x), y));
        }
    }
    painter.setPen(Qt::NoPen);
}

void EvolutionDiagramPainter::paintLabel(QPainter& painter, const Scene::Line& line) const {
    const double top = line.centre - scene_.halfThickness(line, line.firstFrame);
    const QPointF at = transform_.toPixel(QPointF(line.left(), top));
    QFont font = painter.font();
    font.setPixelSize(std::clamp(int(0.9 * transform_.scaleY()), 8, 11));
    painter.setFont(font);
    painter.setPen(DiagramStyle::kAxis);
    painter.drawText(at + QPointF(2.0, -2.0), QStringLiteral("#%1").arg(line.track));
    painter.setPen(Qt::NoPen);
}

void EvolutionDiagramPainter::paintHover(QPainter& painter,
                                         const EvolutionDiagramScene::Item& item) const {
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setClipRect(transform_.plot, Qt::IntersectClip);
    painter.setBrush(Qt::NoBrush);
    const QPainterPath path =
        item.kind == Scene::ItemKind::Line
            ? linePath(scene_.lines()[item.index], scene_.lines()[item.index].centre,
                       kMinSelectedHalfPixels)
            : bandPath(scene_.bands()[item.index], kMinSelectedHalfPixels);
    // A white rim under the colour keeps the outline visible on dark lines and bright bands.
    painter.setPen(QPen(Qt::white, 4.0));
    painter.drawPath(path);
    painter.setPen(QPen(DiagramStyle::kHover, 2.0));
    painter.drawPath(path);
    painter.restore();
}

void EvolutionDiagramPainter::paintDraggedLine(QPainter& painter, std::uint32_t line,
                                               double centre) const {
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setClipRect(transform_.plot, Qt::IntersectClip);
    const Scene::Line& dragged = scene_.lines()[line];
    painter.setPen(QPen(DiagramStyle::kHover, 1.0, Qt::DashLine));
    painter.setBrush(withAlpha(DiagramStyle::kLine, 0.6));
    painter.drawPath(linePath(dragged, centre, kMinSelectedHalfPixels));
    painter.restore();
}

} // namespace coalesce::views
