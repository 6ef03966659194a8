#pragma once
// The "Comparison" dock (ARCHITECTURE.md §7): the set-up editor (which runs of the current data
// set are compared, their stacked order, "align to first run"), the frames table (one row per
// frame: each run's clusters and largest cluster, the adjusted Rand index of each neighbouring
// pair; the current frame's row marked and kept in sight) and the matches table of the current
// frame for one neighbouring pair (A cluster, B cluster, shared molecules, Jaccard; rows shaded
// by the share of the selection their clusters hold).
//
// It computes nothing: the window hands it each comparison (setComparison()) as a job finishes.
// Edits are requests the window turns into undo steps: setupEdited(), selectionRequested() (a
// clicked match row selects the track of its A cluster in run A, or, clicked in the B column,
// of its B cluster in run B), frameRequested() (a clicked frame row). Ctrl+C copies the
// selected frame rows as TSV; "Export CSV…" writes the comparison as `coalesce compare`'s
// frames.csv. GUI thread only; the Workbench must outlive the panel.

#include "model/ComparisonSetup.h"
#include "model/Selection.h"
#include "model/Workbench.h"
#include "model/data/RunComparison.h"

#include <QString>
#include <QWidget>
#include <memory>
#include <vector>

class QComboBox;
class QLabel;
class QModelIndex;
class QPushButton;
class QSortFilterProxyModel;
class QTableView;

namespace coalesce::views {

class ComparisonFramesModel;
class ComparisonMatchesModel;
class ComparisonSetupEditor;

class ComparisonPanel : public QWidget {
    Q_OBJECT

public:
    explicit ComparisonPanel(model::Workbench& workbench, QWidget* parent = nullptr);

    ComparisonSetupEditor& setupEditor() { return *editor_; }
    const ComparisonFramesModel& framesModel() const { return *frames_; }
    const ComparisonMatchesModel& matchesModel() const { return *matches_; }
    QTableView& framesTable() { return *framesTable_; }
    QTableView& matchesTable() { return *matchesTable_; }
    // Which neighbouring pair the matches table shows (runs pair, pair + 1).
    std::size_t shownPair() const { return pair_; }
    void setShownPair(std::size_t pair);

    // The selected frame rows as toTsv() gives them, in the table's order.
    QString selectedFramesAsTsv() const;
    // Writes the comparison as frames.csv (model/io/ComparisonCsv.h) to `path`; false when
    // there is none or it cannot be written (failed() says why).
    bool exportFramesCsv(const QString& path);

public Q_SLOTS:
    // The comparison of `runs` of data set `dataSet`, as the window's job made it; null: none.
    void setComparison(coalesce::model::DataSetId dataSet,
                       const std::vector<coalesce::model::ClusterRunId>& runs,
                       std::shared_ptr<const coalesce::model::RunComparison> comparison);
    // A comparison is being computed: the tables show the last one until it comes.
    void setComputing(bool computing);

Q_SIGNALS:
    void setupEdited(coalesce::model::DataSetId dataSet,
                     const coalesce::model::ComparisonSetup& setup, const QString& text);
    void selectionRequested(const coalesce::model::Selection& selection);
    void frameRequested(std::size_t frame);
    void exported(const QString& message);
    // An export could not be written, or a clicked match named a cluster its run lacks.
    void failed(const QString& message);

protected:
    // QTableView copies only its current cell on Ctrl+C: take the key first.
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    // The current frame's row marked and in sight, and its matches.
    void showCurrentFrame();
    void showMatches();
    // The Workbench's selection as shaded match rows.
    void showSelection();
    void syncCaption();
    void onMatchClicked(const QModelIndex& index);
    void askForExport();
    QString runName(std::size_t position) const;

    model::Workbench& workbench_;
    ComparisonSetupEditor* editor_;
    ComparisonFramesModel* frames_;
    ComparisonMatchesModel* matches_;
    QSortFilterProxyModel* matchesProxy_;
    QTableView* framesTable_;
    QTableView* matchesTable_;
    QLabel* caption_;
    QLabel* emptyHint_;
    QLabel* matchesCaption_;
    QComboBox* pairChooser_;
    QPushButton* exportButton_;
    model::DataSetId dataSet_ = model::kNoDataSet;
    std::vector<model::ClusterRunId> runs_; // compared, top to bottom
    std::shared_ptr<const model::RunComparison> comparison_;
    std::size_t pair_ = 0;
    bool computing_ = false;
};

} // namespace coalesce::views
