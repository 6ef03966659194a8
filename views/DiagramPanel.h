#pragma once
// The "Evolution" dock (ARCHITECTURE.md §7): the active run's evolution diagram — or, when the
// current data set compares runs, one diagram per compared run stacked on one time axis
// (DiagramStack, model::diagramStackRuns) — with a toolbar (line order, "selected and connected
// only", Fit, Reset moved lines, Export as SVG / PDF / PNG of the visible part or the whole
// diagram, the gestures; stacked, "Align to first run") and the filter, a form generated from
// model::DiagramFilter::parameters(). The toolbar and the filter act on the active run; a press
// on a stacked diagram asks to make its run active. Reads the Workbench (runs shown, their
// DiagramStates, current frame) and writes back only through its signals: the window turns
// edits into undo steps and the layout controller hands back the scenes to show. GUI thread
// only; the Workbench must outlive the panel.

#include "model/Workbench.h"
#include "views/DiagramStack.h"
#include "views/EvolutionDiagram.h"

#include <QString>
#include <QWidget>
#include <cstdint>
#include <memory>
#include <optional>

class QCheckBox;
class QComboBox;
class QLabel;
class QToolButton;

namespace coalesce::views {

class ParameterEditor;

class DiagramPanel : public QWidget {
    Q_OBJECT

public:
    explicit DiagramPanel(model::Workbench& workbench, QWidget* parent = nullptr);

    // The active run's diagram (the top one when it is not among those stacked).
    EvolutionDiagram& diagram();
    // Every diagram shown with its run, top first.
    DiagramStack& stack() { return *stack_; }
    ParameterEditor& filterEditor() { return *filter_; }
    // The run the toolbar acts on (the active one); kNoClusterRun for none.
    model::ClusterRunId run() const { return run_; }

    // What to draw for `run`, made off the GUI thread; dropped unless `run` is one shown.
    // Null: the run's layout is being computed.
    void setScene(model::ClusterRunId run, std::shared_ptr<const EvolutionDiagramScene> scene);
    // Writes the diagram to `path` (format from its suffix), the visible part or all of it;
    // reports through exported() / exportFailed().
    void exportTo(const QString& path, bool wholeDiagram);

Q_SIGNALS:
    // Edits of run `run`'s DiagramState, for the window to make undo steps of.
    void filterEdited(coalesce::model::ClusterRunId run, const QString& text);
    void orderRequested(coalesce::model::ClusterRunId run,
                        coalesce::model::DiagramState::Order order);
    void connectedOnlyRequested(coalesce::model::ClusterRunId run, bool on);
    void resetMovesRequested(coalesce::model::ClusterRunId run);
    void trackMoveRequested(coalesce::model::ClusterRunId run, std::uint32_t track, double centre);
    // Not an edit: kept in the DiagramState without an undo step, as camera moves are.
    void viewportChanged(coalesce::model::ClusterRunId run,
                         const std::optional<coalesce::model::DiagramViewport>& viewport);
    void frameRequested(std::size_t frame);
    // The "Align to first run" box of stacked diagrams, for the window to make an undo step of
    // the data set's comparison set-up.
    void alignToFirstRequested(bool on);
    // A press on the stacked diagram of `run`, which is not the active one.
    void runActivationRequested(coalesce::model::ClusterRunId run);
    // The diagrams shown changed (runs, their number): whoever listens to them binds anew.
    void diagramsChanged();
    void exported(const QString& message);
    void exportFailed(const QString& message);

private:
    QToolButton* makeButton(const char* name, const QString& text, const QString& tip);
    void showExportDialog(bool wholeDiagram);
    // The Workbench's runs shown and the active one's state into the stack and the controls.
    void sync();
    void syncState();
    // The active run's title and what its diagram shows, over the toolbar.
    void captionRun();
    static QString summaryOf(const EvolutionDiagramScene& scene);
    // The viewport of run `run`'s DiagramState into its diagram.
    void syncViewport(model::ClusterRunId run);

    model::Workbench& workbench_;
    DiagramStack* stack_;
    ParameterEditor* filter_;
    QComboBox* order_;
    QCheckBox* connectedOnly_;
    QCheckBox* alignToFirst_;
    QToolButton* reset_;
    QToolButton* export_;
    QToolButton* legend_;
    QLabel* caption_;
    model::ClusterRunId run_ = model::kNoClusterRun;
    bool syncing_ = false; // the controls are being set from the model: no edits
};

} // namespace coalesce::views
