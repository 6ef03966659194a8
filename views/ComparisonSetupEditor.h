#pragma once
// The set-up half of the "Comparison" dock (ARCHITECTURE.md §7): the current data set's runs as
// a checkable list, compared runs first in their stacked order (top to bottom; the first is run
// A), then the others; Up / Down move a compared run; "Align to first run" is the set-up's
// alignToFirst. Shows the Workbench's set-up and never changes it: each edit is
// setupEdited(), which the window turns into an undo step. GUI thread only; the Workbench must
// outlive the editor.

#include "model/ComparisonSetup.h"
#include "model/Workbench.h"

#include <QString>
#include <QWidget>

class QCheckBox;
class QListWidget;
class QToolButton;

namespace coalesce::views {

class ComparisonSetupEditor : public QWidget {
    Q_OBJECT

public:
    explicit ComparisonSetupEditor(model::Workbench& workbench, QWidget* parent = nullptr);

    // The list's rows: run ids, compared ones first.
    std::vector<model::ClusterRunId> listedRuns() const;

public Q_SLOTS:
    // The current data set's runs and set-up, anew.
    void sync();

Q_SIGNALS:
    // The user asks for `setup` on data set `dataSet`; `text` names the edit ("Compare Run tw").
    void setupEdited(coalesce::model::DataSetId dataSet,
                     const coalesce::model::ComparisonSetup& setup, const QString& text);

private:
    void onItemChanged();
    void moveCurrent(int delta);
    void syncButtons();
    void edit(model::ComparisonSetup setup, const QString& text);

    model::Workbench& workbench_;
    QListWidget* list_;
    QToolButton* up_;
    QToolButton* down_;
    QCheckBox* align_;
    bool syncing_ = false; // the list is being filled, not edited
};

} // namespace coalesce::views
