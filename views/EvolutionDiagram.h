#pragma once
// The evolution diagram widget (ARCHITECTURE.md §7): time runs to the right, each shown track
// is a line whose thickness is √size, flow groups are bands between lines. Knows nothing of the
// Workbench: the owner hands it a scene (built off the GUI thread), the current frame and what
// to highlight, and listens to its signals for picks, hover, frame clicks, line moves and the
// viewport. GUI thread only; QPainter on a cached image of the static part, so panning redraws
// only the strip that comes into view.
//
// Mouse: wheel zooms at the cursor (Ctrl+wheel: time only, Shift+wheel: tracks only); drag
// on empty space or with the middle button pans; click a line or band selects it (Shift+click
// adds, Ctrl+click toggles); click empty space or the time axis sets the current frame
// (dragging along the axis scrubs); Shift+drag selects the lines in a rubber band (adding with
// Ctrl+Shift); drag a selected line, or any line with Alt, up or down to move it. Resting the
// mouse on an item shows what it is. Keys: F fit, +/- zoom, Esc clears the selection.

#include "views/DiagramDecorations.h"
#include "views/DiagramHighlight.h"
#include "views/DiagramTransform.h"
#include "views/EvolutionDiagramPainter.h"
#include "views/EvolutionDiagramScene.h"

#include <QImage>
#include <QWidget>
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace coalesce::views {

class EvolutionDiagram : public QWidget {
    Q_OBJECT

public:
    enum class PickMode { Replace, Add, Toggle };
    Q_ENUM(PickMode)

    explicit EvolutionDiagram(QWidget* parent = nullptr);

    // What is shown; never null (an empty scene for no run). A fitted view stays fitted.
    void setScene(std::shared_ptr<const EvolutionDiagramScene> scene);
    const EvolutionDiagramScene& scene() const { return *scene_; }

    // Shown in place of the diagram while the scene has no lines ("no run", "nothing passes
    // the filter").
    void setPlaceholderText(const QString& text);

    void setCurrentFrame(std::size_t frame);
    std::size_t currentFrame() const { return currentFrame_; }
    // The legend (thickness mapping and symbols) in a strip under the time axis; on.
    void setLegendVisible(bool visible);
    bool isLegendVisible() const { return legend_; }
    // The time axis under the plot; on. Off (a diagram stacked above another that shows it),
    // the plot takes its place and the time cursor is a line only.
    void setTimeAxisVisible(bool visible);
    bool isTimeAxisVisible() const { return axis_; }
    // The frames a fitted view spans (first, last), in place of the scene's own: stacked
    // diagrams fit one common time range. nullopt: the scene's.
    void setFittedFrames(std::optional<std::pair<double, double>> frames);
    // Drawn red; by track ID and flow-group index (run.flowGroups()), any order.
    void setSelection(std::vector<std::uint32_t> tracks, std::vector<std::uint32_t> groups);
    const DiagramHighlight& highlight() const { return highlight_; }
    // Outlined as if hovered: what another view hovers (brushing).
    void setBrushed(std::vector<std::uint32_t> tracks, std::vector<std::uint32_t> groups);
    // Per track ID 0..1: how much of it another run's selection shares (shaded); empty: none.
    void setOverlap(std::vector<float> overlap);

    // nullopt fits the whole diagram (and keeps fitting it as the scene changes).
    void setViewport(std::optional<model::DiagramViewport> viewport);
    model::DiagramViewport viewport() const;
    bool isFitted() const { return !viewport_.has_value(); }
    void fit();

    // Where things are, in widget pixels (for the panel, exports and tests).
    QRectF plotRect() const;
    QRectF axisRect() const;
    DiagramTransform transform() const { return {viewport(), plotRect()}; }
    // What resting the mouse on `item` shows.
    QString describe(const EvolutionDiagramScene::Item& item, double atFrame) const;
    // The tooltip at widget pixel `at`; empty over nothing.
    QString toolTipAt(QPointF at) const;
    // The lines and bands in view at the last full redraw of the static part, and how many
    // full redraws there were (a pan by whole pixels repaints only the strip that comes in).
    DiagramItemCount drawnItems() const { return drawn_; }
    std::size_t fullRedraws() const { return fullRedraws_; }
    // The gestures, for the panel's help button.
    static QString gestureHelp();
    // `current` (ascending) after a pick of `items` in `mode`, ascending.
    static std::vector<std::uint32_t> applyPick(std::vector<std::uint32_t> current,
                                                std::vector<std::uint32_t> items, PickMode mode);

Q_SIGNALS:
    void tracksPicked(const std::vector<std::uint32_t>& tracks,
                      coalesce::views::EvolutionDiagram::PickMode mode);
    void flowGroupPicked(std::uint32_t group, coalesce::views::EvolutionDiagram::PickMode mode);
    // Exactly one of the two is set: the hovered line's track, or the hovered band's group.
    void hovered(std::optional<std::uint32_t> track, std::optional<std::uint32_t> group);
    void hoverCleared();
    void frameClicked(std::size_t frame);
    // The user dropped the line of `track` with its centre at `centre` (diagram units).
    void trackMoved(std::uint32_t track, double centre);
    // nullopt: fitted.
    void viewportChanged(const std::optional<coalesce::model::DiagramViewport>& viewport);

protected:
    bool event(QEvent* event) override; // tooltips
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    // What a press with the left or middle button turns into (EvolutionDiagramInput.cpp).
    enum class Gesture { None, Click, Pan, RubberBand, MoveLine, Scrub };

    // Brings the cached image of the static part up to the current view: reuses it shifted
    // after a pan by whole pixels, repaints only what came into view.
    void updateStaticImage();
    void paintStatic(QPainter& painter, const QRect& region) const;
    void invalidateStatic();
    DiagramDecorations::Layout decorationsLayout() const;
    void changeViewport(const model::DiagramViewport& viewport);
    void zoomAt(QPointF pixel, double factorX, double factorY);
    std::optional<EvolutionDiagramScene::Item> itemAt(QPointF pixel) const;
    void setHover(std::optional<EvolutionDiagramScene::Item> item);
    std::size_t frameAt(double pixelX) const;
    static PickMode modeOf(Qt::KeyboardModifiers modifiers);
    void finishGesture(QMouseEvent* event);

    std::shared_ptr<const EvolutionDiagramScene> scene_;
    std::optional<model::DiagramViewport> viewport_;
    std::size_t currentFrame_ = 0;
    DiagramHighlight highlight_;
    std::vector<EvolutionDiagramScene::Item> brushed_;
    std::vector<std::uint32_t> brushedTracks_, brushedGroups_;
    std::optional<EvolutionDiagramScene::Item> hover_;
    QString placeholder_;
    bool legend_ = true;
    bool axis_ = true;
    std::optional<std::pair<double, double>> fittedFrames_;

    // The static part: background, grid and items, as last painted.
    QImage static_;
    QImage spare_; // the one before, reused for the next
    const EvolutionDiagramScene* staticScene_ = nullptr;
    DiagramTransform staticTransform_;
    DiagramDetail detail_;
    bool staticValid_ = false;
    DiagramItemCount drawn_;
    std::size_t fullRedraws_ = 0;

    Gesture gesture_ = Gesture::None;
    Qt::MouseButton button_ = Qt::NoButton;
    QPointF pressPixel_;
    QPointF lastPixel_;
    Qt::KeyboardModifiers pressModifiers_;
    std::optional<EvolutionDiagramScene::Item> pressItem_;
    model::DiagramViewport pressViewport_;
    double moveOffset_ = 0.0;   // cursor y minus the dragged line's centre, diagram units
    double moveCentre_ = 0.0;   // where the dragged line is now
    bool gestureMoved_ = false; // past the click threshold
};

} // namespace coalesce::views
