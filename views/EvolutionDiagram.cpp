// EvolutionDiagram's state, painting and descriptions; its input is in EvolutionDiagramInput.cpp.
#include "views/EvolutionDiagram.h"

#include "views/DiagramDecorations.h"
#include "views/DiagramStyle.h"

#include <QEvent>
#include <QHelpEvent>
#include <QPaintEvent>
#include <QPainter>
#include <QRegion>
#include <QToolTip>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <utility>

namespace coalesce::views {
namespace {

using Scene = EvolutionDiagramScene;

std::vector<std::uint32_t> sortedUnique(std::vector<std::uint32_t> values) {
    std::ranges::sort(values);
    values.erase(std::unique(values.begin(), values.end()), values.end());
    return values;
}

bool sameScale(const DiagramTransform& a, const DiagramTransform& b) {
    const auto close = [](double x, double y) { return std::abs(x - y) <= 1e-9 * std::abs(x); };
    return a.plot == b.plot && close(a.scaleX(), b.scaleX()) && close(a.scaleY(), b.scaleY());
}

QString percent(double share) {
    return QStringLiteral("%1 %").arg(100.0 * share, 0, 'f', share < 0.1 ? 1 : 0);
}

} // namespace

EvolutionDiagram::EvolutionDiagram(QWidget* parent)
    : QWidget(parent), scene_(std::make_shared<Scene>()) {
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    // Small enough to share the log's row without making it taller.
    setMinimumSize(240, 56);
    setAttribute(Qt::WA_OpaquePaintEvent);
}

void EvolutionDiagram::setScene(std::shared_ptr<const EvolutionDiagramScene> scene) {
    scene_ = scene ? std::move(scene) : std::make_shared<Scene>();
    hover_.reset();
    gesture_ = Gesture::None;
    // Brushed items are kept by ID: find them again in the new scene.
    setBrushed(brushedTracks_, brushedGroups_);
    invalidateStatic();
}

void EvolutionDiagram::setPlaceholderText(const QString& text) {
    placeholder_ = text;
    update();
}

void EvolutionDiagram::setLegendVisible(bool visible) {
    if (visible == legend_)
        return;
    legend_ = visible;
    invalidateStatic(); // the plot changes height
}

void EvolutionDiagram::setTimeAxisVisible(bool visible) {
    if (visible == axis_)
        return;
    axis_ = visible;
    invalidateStatic(); // the plot changes height
}

void EvolutionDiagram::setFittedFrames(std::optional<std::pair<double, double>> frames) {
    if (frames == fittedFrames_)
        return;
    fittedFrames_ = frames;
    if (!viewport_)
        update();
}

void EvolutionDiagram::setCurrentFrame(std::size_t frame) {
    if (frame == currentFrame_)
        return;
    currentFrame_ = frame;
    update();
}

void EvolutionDiagram::setSelection(std::vector<std::uint32_t> tracks,
                                    std::vector<std::uint32_t> groups) {
    tracks = sortedUnique(std::move(tracks));
    groups = sortedUnique(std::move(groups));
    if (tracks == highlight_.selectedTracks && groups == highlight_.selectedGroups)
        return;
    highlight_.selectedTracks = std::move(tracks);
    highlight_.selectedGroups = std::move(groups);
    invalidateStatic();
}

void EvolutionDiagram::setBrushed(std::vector<std::uint32_t> tracks,
                                  std::vector<std::uint32_t> groups) {
    brushedTracks_ = sortedUnique(std::move(tracks));
    brushedGroups_ = sortedUnique(std::move(groups));
    brushed_.clear();
    for (const std::uint32_t track : brushedTracks_)
        if (const auto line = scene_->lineOfTrack(track))
            brushed_.push_back({Scene::ItemKind::Line, *line});
    for (const std::uint32_t group : brushedGroups_)
        if (const auto band = scene_->bandOfGroup(group))
            brushed_.push_back({Scene::ItemKind::Band, *band});
    update();
}

void EvolutionDiagram::setOverlap(std::vector<float> overlap) {
    if (overlap == highlight_.overlap)
        return;
    highlight_.overlap = std::move(overlap);
    invalidateStatic();
}

void EvolutionDiagram::setViewport(std::optional<model::DiagramViewport> viewport) {
    // A viewport that is no area (from a damaged file) shows the whole diagram instead.
    if (viewport &&
        !(std::isfinite(viewport->firstFrame) && std::isfinite(viewport->lastFrame) &&
          std::isfinite(viewport->top) && std::isfinite(viewport->bottom) &&
          viewport->lastFrame > viewport->firstFrame && viewport->bottom > viewport->top))
        viewport.reset();
    if (viewport == viewport_)
        return;
    viewport_ = viewport;
    update();
}

model::DiagramViewport EvolutionDiagram::viewport() const {
    if (viewport_)
        return *viewport_;
    model::DiagramViewport fitted = DiagramTransform::fitting(scene_->bounds());
    if (fittedFrames_) {
        fitted.firstFrame = fittedFrames_->first;
        fitted.lastFrame = fittedFrames_->second;
    }
    return fitted;
}

void EvolutionDiagram::fit() {
    if (!viewport_)
        return;
    viewport_.reset();
    update();
    Q_EMIT viewportChanged(std::nullopt);
}

DiagramDecorations::Layout EvolutionDiagram::decorationsLayout() const {
    DiagramDecorations::Layout layout =
        DiagramDecorations::layout(QSizeF(size()), scene_->timesteps(), legend_);
    if (!axis_) {
        // The plot reaches down to the legend (or the bottom); the axis is a line under it.
        layout.plot.setBottom(layout.axis.bottom());
        layout.axis = QRectF(layout.axis.left(), layout.plot.bottom(), layout.axis.width(), 0.0);
    }
    return layout;
}

QRectF EvolutionDiagram::plotRect() const {
    return decorationsLayout().plot;
}

QRectF EvolutionDiagram::axisRect() const {
    return decorationsLayout().axis;
}

void EvolutionDiagram::invalidateStatic() {
    staticValid_ = false;
    update();
}

void EvolutionDiagram::paintStatic(QPainter& painter, const QRect& region) const {
    const DiagramTransform now = transform();
    DiagramDecorations(now, scene_->timesteps(), scene_->frameCount())
        .paintBackground(painter, QRectF(region));
    EvolutionDiagramPainter(*scene_, now, highlight_).paintItems(painter, region, detail_);
}

void EvolutionDiagram::updateStaticImage() {
    const DiagramTransform now = transform();
    const qreal ratio = devicePixelRatioF();
    const QSize pixels = (QSizeF(size()) * ratio).toSize();
    const QRect plot = now.plot.toAlignedRect();
    const bool reusable = staticValid_ && staticScene_ == scene_.get() &&
                          static_.size() == pixels && sameScale(now, staticTransform_);
    if (reusable && now.viewport == staticTransform_.viewport)
        return;
    // A pan by whole pixels: keep what stays in view, paint what comes in.
    const double dx =
        (staticTransform_.viewport.firstFrame - now.viewport.firstFrame) * now.scaleX();
    const double dy = (staticTransform_.viewport.top - now.viewport.top) * now.scaleY();
    const QPoint shift(int(std::lround(dx)), int(std::lround(dy)));
    const bool whole = std::abs(dx - shift.x()) < 1e-3 && std::abs(dy - shift.y()) < 1e-3 &&
                       std::abs(shift.x()) < plot.width() && std::abs(shift.y()) < plot.height();
    // Two images in turn: a new 6 MB image per frame costs its page faults every time.
    QImage next = std::move(spare_);
    if (next.size() != pixels || next.format() != QImage::Format_ARGB32_Premultiplied)
        next = QImage(pixels, QImage::Format_ARGB32_Premultiplied);
    next.setDevicePixelRatio(ratio);
    next.fill(DiagramStyle::kBackground);
    QPainter painter(&next);
    if (reusable && whole) {
        painter.save();
        painter.setClipRect(plot);
        painter.drawImage(shift, static_);
        painter.restore();
        const QRegion exposed = QRegion(plot) - QRegion(plot.translated(shift));
        for (const QRect& strip : exposed)
            paintStatic(painter, strip);
    } else {
        const EvolutionDiagramScene::Visible visible = scene_->itemsIn(now.toDiagram(now.plot));
        if (!reusable)
            detail_ = DiagramDetail::choose(*scene_, now, visible, DiagramDetail::kScreen);
        DiagramDecorations(now, scene_->timesteps(), scene_->frameCount())
            .paintBackground(painter, QRectF(plot));
        drawn_ = EvolutionDiagramPainter(*scene_, now, highlight_)
                     .paintItems(painter, plot, detail_, &visible);
        ++fullRedraws_;
    }
    painter.end();
    spare_ = std::exchange(static_, std::move(next));
    staticScene_ = scene_.get();
    staticTransform_ = now;
    staticValid_ = true;
}

void EvolutionDiagram::paintEvent(QPaintEvent*) {
    updateStaticImage();
    QPainter painter(this);
    painter.drawImage(QPointF(0.0, 0.0), static_);
    const DiagramTransform now = transform();
    const QRectF axis = axisRect();
    const DiagramDecorations decorations(now, scene_->timesteps(), scene_->frameCount());
    if (axis_)
        decorations.paintTimeAxis(painter, axis);
    if (scene_->lines().empty()) {
        painter.setPen(DiagramStyle::kAxis);
        painter.drawText(now.plot, Qt::AlignCenter | Qt::TextWordWrap, placeholder_);
        return;
    }
    const EvolutionDiagramPainter items(*scene_, now, highlight_);
    for (const Scene::Item& item : brushed_)
        items.paintHover(painter, item);
    if (hover_)
        items.paintHover(painter, *hover_);
    if (gesture_ == Gesture::MoveLine && gestureMoved_ && pressItem_)
        items.paintDraggedLine(painter, pressItem_->index, moveCentre_);
    if (currentFrame_ < scene_->frameCount())
        decorations.paintTimeCursor(painter, axis, currentFrame_, axis_);
    if (legend_)
        decorations.paintLegend(painter, decorationsLayout().legend, scene_->maxSize());
    if (gesture_ == Gesture::RubberBand && gestureMoved_) {
        painter.setPen(QPen(DiagramStyle::kTimeCursor, 1.0, Qt::DashLine));
        QColor fill = DiagramStyle::kTimeCursor;
        fill.setAlpha(40);
        painter.setBrush(fill);
        painter.drawRect(QRectF(pressPixel_, lastPixel_).normalized());
    }
}

void EvolutionDiagram::resizeEvent(QResizeEvent*) {
    invalidateStatic();
}

bool EvolutionDiagram::event(QEvent* event) {
    if (event->type() == QEvent::ToolTip) {
        const auto* help = static_cast<QHelpEvent*>(event);
        const QString text = toolTipAt(help->pos());
        if (text.isEmpty())
            QToolTip::hideText();
        else
            QToolTip::showText(help->globalPos(), text, this);
        return true;
    }
    return QWidget::event(event);
}

QString EvolutionDiagram::toolTipAt(QPointF at) const {
    if (!plotRect().contains(at))
        return {};
    const auto item = itemAt(at);
    return item ? describe(*item, transform().diagramX(at.x())) : QString();
}

QString EvolutionDiagram::describe(const EvolutionDiagramScene::Item& item, double atFrame) const {
    if (item.kind == Scene::ItemKind::Band) {
        const Scene::Band& band = scene_->bands()[item.index];
        const model::FlowGroup group = scene_->groups().group(band.group);
        const auto share = [&](std::uint32_t track, std::size_t frame) {
            const auto line = scene_->lineOfTrack(track);
            const std::uint32_t size = line ? scene_->sizeAt(scene_->lines()[*line], frame) : 0;
            return size == 0 ? QStringLiteral("–") : percent(double(group.count()) / size);
        };
        const QString molecules =
            group.count() == 1 ? tr("1 molecule") : tr("%1 molecules").arg(group.count());
        return tr("Flow group: %1").arg(molecules) + '\n' +
               tr("frame %1 → %2 (%3 frames)")
                   .arg(group.fromFrame)
                   .arg(group.toFrame)
                   .arg(group.travelTime()) +
               '\n' + tr("track #%1 → #%2").arg(group.fromTrack).arg(group.toTrack) + '\n' +
               tr("%1 of #%2, %3 of #%4")
                   .arg(share(group.fromTrack, group.fromFrame))
                   .arg(group.fromTrack)
                   .arg(share(group.toTrack, group.toFrame))
                   .arg(group.toTrack);
    }
    const Scene::Line& line = scene_->lines()[item.index];
    const auto frame = std::size_t(
        std::clamp(std::lround(atFrame), long(line.firstFrame), long(line.lastFrame())));
    const auto ending = [&](Scene::LineEnd end, std::uint32_t partner, bool start) {
        switch (end) {
        case Scene::LineEnd::Vapour:
            return start ? tr("born from the vapour") : tr("dies into the vapour");
        case Scene::LineEnd::Track:
            return start ? tr("split off #%1").arg(partner) : tr("merged into #%1").arg(partner);
        case Scene::LineEnd::Open:
            break;
        }
        return start ? tr("present from frame %1").arg(line.firstFrame)
                     : tr("present until frame %1").arg(line.lastFrame());
    };
    QString text = tr("Track #%1").arg(line.track) + '\n' +
                   tr("size %1 at frame %2").arg(scene_->sizeAt(line, frame)).arg(frame) + '\n' +
                   tr("frames %1–%2 (%3)")
                       .arg(line.firstFrame)
                       .arg(line.lastFrame())
                       .arg(line.frames == 1 ? tr("1 frame") : tr("%1 frames").arg(line.frames)) +
                   '\n' + ending(line.start, line.startPartner, true) + " · " +
                   ending(line.end, line.endPartner, false);
    if (line.merges > 0 || line.splits > 0)
        text += '\n' + tr("%1 merged in · %2 split off").arg(line.merges).arg(line.splits);
    return text;
}

std::vector<std::uint32_t> EvolutionDiagram::applyPick(std::vector<std::uint32_t> current,
                                                       std::vector<std::uint32_t> items,
                                                       PickMode mode) {
    items = sortedUnique(std::move(items));
    if (mode == PickMode::Replace)
        return items;
    current = sortedUnique(std::move(current));
    std::vector<std::uint32_t> result;
    if (mode == PickMode::Add)
        std::ranges::set_union(current, items, std::back_inserter(result));
    else
        std::ranges::set_symmetric_difference(current, items, std::back_inserter(result));
    return result;
}

QString EvolutionDiagram::gestureHelp() {
    return tr("Wheel: zoom at the cursor (Ctrl: time only, Shift: tracks only)\n"
              "Drag on empty space or middle-drag: pan · F: fit\n"
              "Click a line or band: select it (Shift adds, Ctrl toggles) · Esc: clear\n"
              "Shift+drag: select the lines in a rectangle (Ctrl+Shift adds)\n"
              "Click empty space or the time axis: go to that frame (drag the axis to scrub)\n"
              "Drag a selected line (or any line with Alt) up or down to move it");
}

} // namespace coalesce::views
