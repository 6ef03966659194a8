#pragma once
// Edit ▸ Undo / Redo: every edit the user makes becomes one step on one QUndoStack, applied
// through the model's (or the view's) own setters. GUI thread; the Workbench and the view
// must outlive it. Camera moves are no steps, as in every 3D tool.

#include "app/ChangeValueCommand.h"
#include "model/Selection.h"
#include "model/ViewSettings.h"
#include "model/Workbench.h"

#include <QObject>
#include <QScopedValueRollback>
#include <QUndoStack>
#include <utility>
#include <vector>

namespace coalesce::views {
class ParticleView;
}

namespace coalesce::app {

class EditHistory : public QObject {
    Q_OBJECT
public:
    EditHistory(model::Workbench& workbench, views::ParticleView& view, QObject* parent);

    QUndoStack& stack() { return stack_; }

    // The one way to make an edit undoable: `apply(after)` now, `apply(before)` on undo. A
    // change to what already is, such as a view re-asking for the value just applied, is no
    // step. See ChangeValueCommand for `mergeKey`.
    // An edit asked for while a step applies (a view echoing the value it was just given) is
    // no step either: the step being undone or redone already holds it.
    template <typename Value, typename Apply>
    void change(const QString& text, const QString& mergeKey, Value before, Value after,
                Apply apply) {
        if (applying_ || before == after)
            return;
        stack_.push(new ChangeValueCommand<Value>(
            text, mergeKey, std::move(before), std::move(after), guarded<Value>(std::move(apply))));
    }

    // The edits that exist, each one change().
    void setParticleType(model::DataSetId dataSet, std::size_t typeIndex, model::ParticleType type);
    // A step of its own: the View menu's switches and modes and the dialogs' OK. (A setting
    // edited live by a slider would call change() with the setting's key, to merge the drag.)
    void setViewSettings(const QString& text, const model::ViewSettings& settings);
    void setSelection(model::Selection selection);
    void setActiveClusterRun(model::ClusterRunId run);
    // One step that takes the run away (and with it its being active), and on undo brings
    // back the same run, active again if it was.
    void removeClusterRun(model::ClusterRunId run);
    // Runs a finished job has added (already in the Workbench), with the run that was active
    // and their data set's comparison set-up before it (a sweep sets one): undo takes them
    // away and puts the set-up back, redo puts the same runs and set-up back.
    void noteAddedClusterRuns(const std::vector<model::ClusterRunId>& runs,
                              model::ClusterRunId activeBefore,
                              const model::ComparisonSetup& comparisonBefore);
    // One field of run `run`'s evolution diagram state (filter, order, moved lines, "connected
    // only"): undo puts back that field alone, leaving the viewport and the others as they
    // are then. A run that is not open takes no step.
    template <typename Field>
    void setDiagramField(model::ClusterRunId run, const QString& text, const QString& mergeKey,
                         Field model::DiagramState::*field, Field value) {
        if (!workbench_.clusterRun(run))
            return;
        change(text, mergeKey, workbench_.diagramState(run).*field, std::move(value),
               [this, run, field](const Field& v) {
                   model::DiagramState state = workbench_.diagramState(run);
                   state.*field = v;
                   workbench_.setDiagramState(run, std::move(state));
               });
    }

    // Data set `dataSet`'s comparison set-up (which runs, their order, "align to first"): undo
    // puts back the whole set-up as it was. A data set that is not open takes no step.
    void setComparison(model::DataSetId dataSet, const QString& text,
                       model::ComparisonSetup setup) {
        if (!workbench_.dataSet(dataSet))
            return;
        change(text, {}, workbench_.comparison(dataSet), std::move(setup),
               [this, dataSet](const model::ComparisonSetup& s) {
                   workbench_.setComparison(dataSet, s);
               });
    }

Q_SIGNALS:
    // A step could not be undone or redone (the message says why); the model is unchanged.
    void failed(const QString& message);

private:
    // Whether run `run` is in the Workbench, as a value of a part of `step`.
    void presenceOf(model::ClusterRunId run, bool before, bool after, QUndoCommand& step);
    // Which run is active; a part of `parent`, or a step of its own without one.
    QUndoCommand* activeRunChange(model::ClusterRunId before, model::ClusterRunId after,
                                  QUndoCommand* parent);

    // `apply`, marked as applying while it runs.
    template <typename Value, typename Apply> auto guarded(Apply apply) {
        return [this, apply = std::move(apply)](const Value& value) {
            const QScopedValueRollback mark(applying_, true);
            apply(value);
        };
    }

    model::Workbench& workbench_;
    views::ParticleView& view_;
    QUndoStack stack_;
    bool applying_ = false;
};

} // namespace coalesce::app
