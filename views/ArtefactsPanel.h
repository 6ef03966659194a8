#pragma once
// The "Artefacts" panel (ARCHITECTURE.md §7): for the runs being compared (the current data
// set's model::ComparisonSetup, or the active run alone when fewer than two are compared) a
// summary side by side, one column per run — flickers, their rate per 1,000 cluster-frames,
// recondensations, box-spanning frames — and the ranked artefacts of the run chosen above the
// list (kind, frame, tracks, score). Clicking a row asks for its tracks and frame
// (artefactChosen(): the window makes the selection an undoable edit and shows the frame). The
// artefacts come from outside (setArtefacts(), computed as a job by the window); a run without
// them yet shows "…". GUI thread only; the Workbench must outlive the panel.

#include "model/ClusterRunId.h"
#include "model/Workbench.h"
#include "model/data/Artefacts.h"

#include <QWidget>
#include <map>
#include <memory>
#include <vector>

class QComboBox;
class QLabel;
class QModelIndex;
class QTableView;
class QTableWidget;

namespace coalesce::views {

class ArtefactTableModel;

class ArtefactsPanel : public QWidget {
    Q_OBJECT

public:
    // The summary's rows, top to bottom.
    enum SummaryRow { FlickersRow, FlickerRateRow, RecondensationsRow, SpanningFramesRow };

    explicit ArtefactsPanel(model::Workbench& workbench, QWidget* parent = nullptr);

    // The artefacts of run `run` (nullptr: not known, e.g. while they are computed).
    void setArtefacts(model::ClusterRunId run, std::shared_ptr<const model::Artefacts> artefacts);
    // The runs of the summary's columns, left to right.
    const std::vector<model::ClusterRunId>& shownRuns() const { return shownRuns_; }
    // The run whose artefacts the list shows; kNoClusterRun when none is shown.
    model::ClusterRunId chosenRun() const;
    // Lists run `run`'s artefacts, when it is one of shownRuns().
    void chooseRun(model::ClusterRunId run);
    const ArtefactTableModel& artefactModel() const { return *model_; }

Q_SIGNALS:
    // The user clicked the row of `artefact`, one of run `run`'s.
    void artefactChosen(coalesce::model::ClusterRunId run,
                        const coalesce::model::Artefact& artefact);

private:
    void syncRuns();    // which runs are shown, from the Workbench
    void syncSummary(); // their columns
    void syncList();    // the chosen run's rows
    void onRowClicked(const QModelIndex& index);

    model::Workbench& workbench_;
    std::map<model::ClusterRunId, std::shared_ptr<const model::Artefacts>> artefacts_;
    std::vector<model::ClusterRunId> shownRuns_;
    QLabel* caption_;
    QTableWidget* summary_;
    QComboBox* runChoice_;
    ArtefactTableModel* model_;
    QTableView* list_;
};

} // namespace coalesce::views
