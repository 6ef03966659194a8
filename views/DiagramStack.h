#pragma once
// The evolution diagrams of several runs stacked on one time axis (ARCHITECTURE.md §7), part of
// the "Evolution" dock (DiagramPanel): one EvolutionDiagram per run, top to bottom, each under
// a title row (the run's colour swatch, title and what it shows). Time is shared: zooming or
// panning along time in one gives every other the same frames (tracks zoom per diagram), fitted
// views span the frames of all the scenes, only the bottom diagram draws the time axis and the
// legend, and every diagram draws the current frame's cursor. With one run there is no title
// row and the diagram is the dock's single one. Knows nothing of the Workbench; reports what
// the user did as signals naming the run. GUI thread only.

#include "model/ClusterRunId.h"
#include "model/DiagramState.h"
#include "views/EvolutionDiagram.h"

#include <QColor>
#include <QString>
#include <QWidget>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

class QLabel;
class QVBoxLayout;

namespace coalesce::views {

class DiagramStack : public QWidget {
    Q_OBJECT

public:
    struct Row {
        model::ClusterRunId run = model::kNoClusterRun;
        QString title;
        QColor colour;
    };

    explicit DiagramStack(QWidget* parent = nullptr);

    // The runs shown, top first (at least one row; kNoClusterRun: an empty diagram). Diagrams
    // are kept by position: one whose run changes is emptied (setScene(nullptr)).
    void setRows(const std::vector<Row>& rows);
    std::size_t size() const { return rows_.size(); }
    model::ClusterRunId runAt(std::size_t i) const { return rows_[i].run; }
    EvolutionDiagram& diagramAt(std::size_t i) const { return *rows_[i].diagram; }
    // nullptr for a run not shown.
    EvolutionDiagram* diagramOf(model::ClusterRunId run) const;

    // What to draw for `run` (ignored when not shown); `summary` goes in its title row.
    void setScene(model::ClusterRunId run, std::shared_ptr<const EvolutionDiagramScene> scene,
                  const QString& summary);
    // The row of the run the dock's toolbar acts on, marked in its title.
    void setActiveRun(model::ClusterRunId run);
    void setCurrentFrame(std::size_t frame);
    void setLegendVisible(bool visible);
    void fit();
    // Every other diagram takes the frames that the one of `run` shows (viewportChanged for each
    // that changes).
    void alignTimeTo(model::ClusterRunId run);

Q_SIGNALS:
    // A press on the diagram of `run` (before the diagram acts on it).
    void diagramPressed(coalesce::model::ClusterRunId run);
    // The viewport of `run` changed: by the user, or following another diagram's time.
    void viewportChanged(coalesce::model::ClusterRunId run,
                         const std::optional<coalesce::model::DiagramViewport>& viewport);
    void frameClicked(std::size_t frame);
    void trackMoved(coalesce::model::ClusterRunId run, std::uint32_t track, double centre);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct Shown {
        model::ClusterRunId run = model::kNoClusterRun;
        QWidget* title = nullptr;
        QLabel* swatch = nullptr;
        QLabel* name = nullptr;
        QLabel* summary = nullptr;
        EvolutionDiagram* diagram = nullptr;
    };
    Shown makeRow();
    // The diagram at `source` changed its viewport to `viewport`: the others follow in time.
    void followTime(std::size_t source, const std::optional<model::DiagramViewport>& viewport);
    // The fitted frames of every diagram: the union of the scenes'.
    void shareFittedFrames();
    std::optional<std::size_t> indexOf(const QObject* diagram) const;

    QVBoxLayout* layout_;
    std::vector<Shown> rows_;
    model::ClusterRunId active_ = model::kNoClusterRun;
    bool legend_ = true;
};

} // namespace coalesce::views
