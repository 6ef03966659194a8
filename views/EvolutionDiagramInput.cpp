// EvolutionDiagram's input: zoom, pan, picks, rubber band, line moves, frame clicks and hover
// (the gestures are listed in EvolutionDiagram.h). The rest of the class is in
// EvolutionDiagram.cpp.
#include "views/DiagramStyle.h"
#include "views/EvolutionDiagram.h"

#include <QApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace coalesce::views {
namespace {

using Scene = EvolutionDiagramScene;

// One wheel notch (120 eighths of a degree) zooms by this factor.
constexpr double kZoomPerNotch = 1.25;
// The closest zoom: one frame across the plot, three one-particle lines high.
constexpr double kMinFrames = 1.0;
constexpr double kMinUnits = 3.0;
// The farthest: four times the whole diagram.
constexpr double kMaxFit = 4.0;

} // namespace

EvolutionDiagram::PickMode EvolutionDiagram::modeOf(Qt::KeyboardModifiers modifiers) {
    if (modifiers & Qt::ShiftModifier)
        return PickMode::Add;
    if (modifiers & Qt::ControlModifier)
        return PickMode::Toggle;
    return PickMode::Replace;
}

std::optional<EvolutionDiagramScene::Item> EvolutionDiagram::itemAt(QPointF pixel) const {
    if (!plotRect().contains(pixel))
        return std::nullopt;
    const DiagramTransform now = transform();
    const double radius = DiagramStyle::kPickRadiusPixels;
    return scene_->hitTest(now.toDiagram(pixel), now.toDiagram(QSizeF(radius, radius)));
}

std::size_t EvolutionDiagram::frameAt(double pixelX) const {
    const double last = std::max(double(scene_->frameCount()) - 1.0, 0.0);
    return std::size_t(std::clamp(std::round(transform().diagramX(pixelX)), 0.0, last));
}

void EvolutionDiagram::setHover(std::optional<EvolutionDiagramScene::Item> item) {
    if (item == hover_)
        return;
    hover_ = item;
    update();
    if (!item) {
        Q_EMIT hoverCleared();
        return;
    }
    if (item->kind == Scene::ItemKind::Line)
        Q_EMIT hovered(scene_->lines()[item->index].track, std::nullopt);
    else
        Q_EMIT hovered(std::nullopt, scene_->bands()[item->index].group);
}

void EvolutionDiagram::changeViewport(const model::DiagramViewport& viewport) {
    if (viewport_ == viewport)
        return;
    viewport_ = viewport;
    update();
    Q_EMIT viewportChanged(viewport);
}

void EvolutionDiagram::zoomAt(QPointF pixel, double factorX, double factorY) {
    const DiagramTransform now = transform();
    const model::DiagramViewport whole = DiagramTransform::fitting(scene_->bounds());
    const double frames = std::clamp(now.frames() / factorX, kMinFrames,
                                     kMaxFit * (whole.lastFrame - whole.firstFrame));
    const double units =
        std::clamp(now.units() / factorY, kMinUnits, kMaxFit * (whole.bottom - whole.top));
    // The diagram point under the cursor stays under it.
    const QPointF at = now.toDiagram(pixel);
    const double u = (pixel.x() - now.plot.left()) / now.plot.width();
    const double v = (pixel.y() - now.plot.top()) / now.plot.height();
    changeViewport({at.x() - u * frames, at.x() + (1.0 - u) * frames, at.y() - v * units,
                    at.y() + (1.0 - v) * units});
}

void EvolutionDiagram::wheelEvent(QWheelEvent* event) {
    const QPoint angle = event->angleDelta();
    // Some platforms turn Shift+wheel into a horizontal wheel.
    const double notches = (angle.y() != 0 ? angle.y() : angle.x()) / 120.0;
    if (notches == 0.0)
        return;
    const double factor = std::pow(kZoomPerNotch, notches);
    const Qt::KeyboardModifiers modifiers = event->modifiers();
    zoomAt(event->position(), modifiers & Qt::ShiftModifier ? 1.0 : factor,
           modifiers & Qt::ControlModifier ? 1.0 : factor);
    event->accept();
}

void EvolutionDiagram::mousePressEvent(QMouseEvent* event) {
    pressPixel_ = lastPixel_ = event->position();
    pressModifiers_ = event->modifiers();
    pressViewport_ = viewport();
    gestureMoved_ = false;
    button_ = event->button();
    pressItem_.reset();
    if (event->button() == Qt::MiddleButton) {
        gesture_ = Gesture::Pan;
        return;
    }
    if (event->button() != Qt::LeftButton) {
        gesture_ = Gesture::None;
        return;
    }
    if (axisRect().contains(pressPixel_)) {
        gesture_ = Gesture::Scrub;
        Q_EMIT frameClicked(frameAt(pressPixel_.x()));
        return;
    }
    pressItem_ = itemAt(pressPixel_);
    if (pressModifiers_ & Qt::ShiftModifier) {
        gesture_ = Gesture::RubberBand;
        return;
    }
    if (pressItem_ && pressItem_->kind == Scene::ItemKind::Line) {
        const Scene::Line& line = scene_->lines()[pressItem_->index];
        if ((pressModifiers_ & Qt::AltModifier) || highlight_.isSelected(line.track)) {
            gesture_ = Gesture::MoveLine;
            moveCentre_ = line.centre;
            moveOffset_ = transform().diagramY(pressPixel_.y()) - line.centre;
            return;
        }
    }
    gesture_ = Gesture::Click;
}

void EvolutionDiagram::mouseMoveEvent(QMouseEvent* event) {
    const QPointF at = event->position();
    if (gesture_ == Gesture::None) {
        const auto item = itemAt(at);
        setHover(item);
        const bool movable = item && item->kind == Scene::ItemKind::Line &&
                             highlight_.isSelected(scene_->lines()[item->index].track);
        setCursor(movable ? Qt::SizeVerCursor : (item ? Qt::PointingHandCursor : Qt::ArrowCursor));
        return;
    }
    lastPixel_ = at;
    if (!gestureMoved_ &&
        (at - pressPixel_).manhattanLength() >= QApplication::startDragDistance()) {
        gestureMoved_ = true;
        if (gesture_ == Gesture::Click)
            gesture_ = Gesture::Pan;
        setHover(std::nullopt);
    }
    if (!gestureMoved_ && gesture_ != Gesture::Scrub)
        return;
    switch (gesture_) {
    case Gesture::Pan: {
        const DiagramTransform start{pressViewport_, plotRect()};
        const double dx = (at.x() - pressPixel_.x()) / start.scaleX();
        const double dy = (at.y() - pressPixel_.y()) / start.scaleY();
        changeViewport({pressViewport_.firstFrame - dx, pressViewport_.lastFrame - dx,
                        pressViewport_.top - dy, pressViewport_.bottom - dy});
        break;
    }
    case Gesture::MoveLine:
        moveCentre_ =
            std::clamp(transform().diagramY(at.y()) - moveOffset_, 0.0, scene_->bounds().bottom());
        update();
        break;
    case Gesture::Scrub:
        Q_EMIT frameClicked(frameAt(at.x()));
        break;
    case Gesture::RubberBand:
        update();
        break;
    case Gesture::Click:
    case Gesture::None:
        break;
    }
}

void EvolutionDiagram::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != button_ || gesture_ == Gesture::None)
        return;
    finishGesture(event);
    gesture_ = Gesture::None;
    button_ = Qt::NoButton;
    update();
}

void EvolutionDiagram::finishGesture(QMouseEvent* event) {
    const auto pick = [&](PickMode mode) {
        if (!pressItem_)
            return;
        if (pressItem_->kind == Scene::ItemKind::Line)
            Q_EMIT tracksPicked({scene_->lines()[pressItem_->index].track}, mode);
        else
            Q_EMIT flowGroupPicked(scene_->bands()[pressItem_->index].group, mode);
    };
    switch (gesture_) {
    case Gesture::Click:
        if (pressItem_)
            pick(modeOf(pressModifiers_));
        else
            Q_EMIT frameClicked(frameAt(event->position().x()));
        break;
    case Gesture::RubberBand:
        if (gestureMoved_) {
            const QRectF box = transform().toDiagram(QRectF(pressPixel_, event->position()));
            Q_EMIT tracksPicked(scene_->tracksIn(box), pressModifiers_ & Qt::ControlModifier
                                                           ? PickMode::Add
                                                           : PickMode::Replace);
        } else {
            pick(PickMode::Add); // a Shift+click
        }
        break;
    case Gesture::MoveLine:
        if (gestureMoved_)
            Q_EMIT trackMoved(scene_->lines()[pressItem_->index].track, moveCentre_);
        else
            pick(modeOf(pressModifiers_));
        break;
    case Gesture::Pan:
    case Gesture::Scrub:
    case Gesture::None:
        break;
    }
}

void EvolutionDiagram::keyPressEvent(QKeyEvent* event) {
    const QPointF centre = plotRect().center();
    switch (event->key()) {
    case Qt::Key_F:
        fit();
        break;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        zoomAt(centre, kZoomPerNotch, kZoomPerNotch);
        break;
    case Qt::Key_Minus:
        zoomAt(centre, 1.0 / kZoomPerNotch, 1.0 / kZoomPerNotch);
        break;
    case Qt::Key_Escape:
        if (highlight_.tracksSelected() || !highlight_.selectedGroups.empty())
            Q_EMIT tracksPicked({}, PickMode::Replace);
        break;
    default:
        QWidget::keyPressEvent(event);
        return;
    }
    event->accept();
}

void EvolutionDiagram::leaveEvent(QEvent*) {
    if (gesture_ == Gesture::None)
        setHover(std::nullopt);
}

} // namespace coalesce::views
