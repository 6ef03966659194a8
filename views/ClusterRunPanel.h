#pragma once
// The criteria panel: pick a criterion, edit its generated parameter form, name the run,
// queue runs or sweep one over a range of its parameters (views/SweepDialog) and ask for them
// to be computed; lists the current data set's finished runs
// (choose the active one, remove one, load one back for an edited copy). Emits requests as
// spec text (a model::RunSpec, the syntax the CLI takes); never runs anything itself. GUI
// thread only.

#include "model/Parameters.h"
#include "model/Workbench.h"

#include <QHash>
#include <QString>
#include <QStringList>
#include <QWidget>
#include <functional>
#include <string>
#include <vector>

class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QTreeWidget;
class QTreeWidgetItem;

namespace coalesce::views {

class ParameterEditor;

class ClusterRunPanel : public QWidget {
    Q_OBJECT

public:
    // A criterion as the panel offers it (the app fills these from the algorithms).
    struct Criterion {
        QString kind;  // the spec's prefix, e.g. "geometric"
        QString title; // for people, e.g. "Geometric (ten Wolde-Frenkel)"
        std::vector<model::ParameterDescriptor> parameters;
    };
    // What the analysis would make of a spec: its run title, or why it cannot run.
    struct SpecCheck {
        QString title;
        QString error; // empty when the spec is valid
    };
    using SpecChecker = std::function<SpecCheck(const QString& spec)>;

    explicit ClusterRunPanel(model::Workbench& workbench, QWidget* parent = nullptr);

    // The criteria to offer, the parameters every run takes besides its criterion's, and
    // the check each spec passes before it may be queued or run.
    void setCriteria(std::vector<Criterion> criteria,
                     std::vector<model::ParameterDescriptor> runParameters, SpecChecker check);

    // The run the editors describe, "kind:key=value,...,name=NAME".
    QString spec() const;
    // Loads "kind:key=value,...,name=NAME" into the editors, with a name not taken yet.
    // Returns the reason when the spec is malformed, the kind unknown or a value rejected;
    // empty on success.
    QString loadSpec(const QString& spec);
    QStringList queue() const;

public Q_SLOTS:
    // Names of the runs being computed for `dataSet`: taken, like those of finished runs.
    void setPendingNames(coalesce::model::DataSetId dataSet, const QStringList& names);

Q_SIGNALS:
    // The user asked for these runs on this data set (a sweep is one spec, model/RunSpecSweep).
    void runsRequested(coalesce::model::DataSetId dataSet, const QStringList& specs);
    // The user chose this run to be shown, or asked to remove it: the window makes each an
    // undoable step.
    void activeRunRequested(coalesce::model::ClusterRunId run);
    void runRemovalRequested(coalesce::model::ClusterRunId run);
    // "Add to Comparison" on a listed run: the window appends it to the comparison set-up.
    void comparisonRequested(coalesce::model::ClusterRunId run);

private:
    void chooseCriterion(int index);
    // The default name, shown in the empty name field: the kind, made unique.
    void syncName();
    // The typed name, else the default shown in its place.
    QString name() const;
    // Re-checks the spec and shows it, its title or the reason it cannot run.
    void syncPreview();
    void syncDataSet();
    void syncRunList();
    void syncActiveRun();
    void addToQueue();
    void removeFromQueue();
    void run();
    void sweep();
    void removeSelectedRun();
    void editCopyOfSelectedRun();
    model::ClusterRunId selectedRun() const;
    // Names of the current data set's runs being computed and of the queue: taken like those
    // of its finished runs.
    std::vector<std::string> unfinishedNames() const;
    // `base`, or the Workbench's next free name for it when a run has or will have it.
    QString uniqueName(const QString& base) const;

    model::Workbench& workbench_;
    std::vector<Criterion> criteria_;
    SpecChecker check_;
    struct Queued {
        QString spec;
        QString name;
    };
    std::vector<Queued> queue_;
    QHash<QString, QString> editedParameters_; // kind → its form's text when left
    QHash<model::DataSetId, QStringList> pendingNames_;
    int shownCriterion_ = -1;

    QLabel* emptyHint_;
    QWidget* content_;
    QComboBox* criterion_;
    ParameterEditor* parameters_;
    ParameterEditor* runParameters_;
    QLineEdit* name_;
    QLineEdit* preview_;
    QLabel* title_;
    QLabel* message_;
    QPushButton* addButton_;
    QPushButton* runButton_;
    QPushButton* sweepButton_;
    QListWidget* queueList_;
    QPushButton* removeQueuedButton_;
    QTreeWidget* runs_;
    QPushButton* removeRunButton_;
    QPushButton* editCopyButton_;
};

} // namespace coalesce::views
