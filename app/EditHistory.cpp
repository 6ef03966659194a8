#include "app/EditHistory.h"

#include "views/ParticleView.h"

#include <stdexcept>

namespace coalesce::app {

EditHistory::EditHistory(model::Workbench& workbench, views::ParticleView& view, QObject* parent)
    : QObject(parent), workbench_(workbench), view_(view) {}

void EditHistory::setParticleType(model::DataSetId dataSet, std::size_t typeIndex,
                                  model::ParticleType type) {
    const model::DataSet* current = workbench_.dataSet(dataSet);
    if (current == nullptr || typeIndex >= current->types().size())
        return;
    model::ParticleType before = current->types()[typeIndex];
    const QString name = QString::fromStdString(before.name);
    // A radius comes from a spin box, step by step: its steps merge. A colour is chosen once.
    const bool radius = before.radius != type.radius;
    const QString text = radius ? tr("Radius of %1").arg(name) : tr("Colour of %1").arg(name);
    const QString mergeKey =
        radius ? QStringLiteral("typeRadius/%1/%2").arg(dataSet).arg(typeIndex) : QString();
    change(text, mergeKey, std::move(before), std::move(type),
           [this, dataSet, typeIndex](const model::ParticleType& value) {
               workbench_.setParticleType(dataSet, typeIndex, value);
           });
}

void EditHistory::setViewSettings(const QString& text, const model::ViewSettings& settings) {
    change(text, QString(), view_.viewSettings(), settings,
           [this](const model::ViewSettings& value) { view_.setViewSettings(value); });
}

void EditHistory::setSelection(model::Selection selection) {
    // Named before `selection` is moved into the step.
    const QString text = selection.particleIds.empty() ? tr("Clear Selection") : tr("Selection");
    change(text, QString(), workbench_.selection(), std::move(selection),
           [this](const model::Selection& value) { workbench_.setSelection(value); });
}

void EditHistory::setActiveClusterRun(model::ClusterRunId run) {
    if (applying_ || run == workbench_.activeClusterRun())
        return;
    stack_.push(activeRunChange(workbench_.activeClusterRun(), run, nullptr));
}

void EditHistory::removeClusterRun(model::ClusterRunId run) {
    const auto data = workbench_.clusterRun(run);
    if (applying_ || !data)
        return;
    auto* step =
        new QUndoCommand(tr("Remove Run %1").arg(QString::fromStdString(data->info().name)));
    // Undo runs the children backwards: the run is back before it is made active again.
    if (workbench_.activeClusterRun() == run)
        activeRunChange(run, model::kNoClusterRun, step);
    presenceOf(run, true, false, *step);
    stack_.push(step);
}

void EditHistory::noteAddedClusterRuns(const std::vector<model::ClusterRunId>& runs,
                                       model::ClusterRunId activeBefore,
                                       const model::ComparisonSetup& comparisonBefore) {
    if (applying_ || runs.empty())
        return;
    auto* step =
        new QUndoCommand(runs.size() == 1 ? tr("Add Run") : tr("Add %1 Runs").arg(runs.size()));
    // The push redoes what is done already: presence and activation apply idempotently.
    for (const model::ClusterRunId run : runs)
        presenceOf(run, false, true, *step);
    activeRunChange(activeBefore, workbench_.activeClusterRun(), step);
    // After the runs on redo (the set-up names them), before they go on undo.
    const model::DataSetId dataSet = workbench_.dataSetOfClusterRun(runs.front());
    if (model::ComparisonSetup after = workbench_.comparison(dataSet); after != comparisonBefore)
        new ChangeValueCommand<model::ComparisonSetup>(
            step->text(), QString(), comparisonBefore, std::move(after),
            guarded<model::ComparisonSetup>([this, dataSet](const model::ComparisonSetup& v) {
                workbench_.setComparison(dataSet, v);
            }),
            step);
    stack_.push(step);
}

void EditHistory::presenceOf(model::ClusterRunId run, bool before, bool after, QUndoCommand& step) {
    // The step keeps the immutable run itself: what undo takes away, redo puts back unchanged.
    const model::DataSetId dataSet = workbench_.dataSetOfClusterRun(run);
    const auto apply = [this, run, dataSet, data = workbench_.clusterRun(run)](bool present) {
        if (!present) {
            workbench_.removeClusterRun(run);
            return;
        }
        try {
            workbench_.restoreClusterRun(run, dataSet, data);
        } catch (const std::invalid_argument& error) {
            Q_EMIT failed(tr("Run %1 could not be put back: %2")
                              .arg(QString::fromStdString(data->info().name), error.what()));
        }
    };
    new ChangeValueCommand<bool>(step.text(), QString(), before, after, guarded<bool>(apply),
                                 &step);
}

QUndoCommand* EditHistory::activeRunChange(model::ClusterRunId before, model::ClusterRunId after,
                                           QUndoCommand* parent) {
    const auto apply = [this](model::ClusterRunId run) { workbench_.setActiveClusterRun(run); };
    const auto data = workbench_.clusterRun(after);
    const QString text = data ? tr("Activate Run %1").arg(QString::fromStdString(data->info().name))
                              : tr("Deactivate Run");
    return new ChangeValueCommand<model::ClusterRunId>(text, QString(), before, after,
                                                       guarded<model::ClusterRunId>(apply), parent);
}

} // namespace coalesce::app
