#include "app/ClusterAnalysisController.h"

#include "algorithms/ClusterAnalysis.h"
#include "algorithms/ClusterRunRequest.h"
#include "algorithms/CriterionRegistry.h"
#include "model/data/Error.h"

#include <algorithm>
#include <stdexcept>
#include <string_view>
#include <utility>

namespace coalesce::app {
namespace {

using RunResults = std::vector<std::shared_ptr<const model::ClusterRun>>;

QString toQt(std::string_view text) {
    return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

} // namespace

ClusterAnalysisController::ClusterAnalysisController(model::Workbench& workbench, JobRunner& jobs,
                                                     QObject* parent)
    : QObject(parent), workbench_(workbench), jobs_(jobs) {
    connect(&jobs_, &JobRunner::jobCancelled, this, &ClusterAnalysisController::onJobCancelled);
    connect(&workbench_, &model::Workbench::dataSetRemoved, this,
            &ClusterAnalysisController::onDataSetRemoved);
}

void ClusterAnalysisController::offerCriteria(views::ClusterRunPanel& panel) {
    std::vector<views::ClusterRunPanel::Criterion> criteria;
    for (const auto& criterion : algorithms::CriterionRegistry::instance().all())
        criteria.push_back(
            {toQt(criterion->kind()), toQt(criterion->title()), criterion->parameters()});
    panel.setCriteria(std::move(criteria), algorithms::ClusterRunRequest::runParameters(),
                      &ClusterAnalysisController::check);
}

views::ClusterRunPanel::SpecCheck ClusterAnalysisController::check(const QString& spec) {
    try {
        return {toQt(algorithms::ClusterRunRequest::parse(spec.toStdString()).title()), {}};
    } catch (const model::Error& error) {
        return {{}, toQt(error.what())};
    }
}

void ClusterAnalysisController::runs(model::DataSetId dataSet, const QStringList& specs,
                                     const QString& observables, Origin origin) {
    const model::DataSet* target = workbench_.dataSet(dataSet);
    if (target == nullptr || specs.isEmpty()) {
        Q_EMIT failed(tr("No data set is open to run cluster criteria on."));
        return;
    }
    // Names taken by the data set's runs and by runs still being computed for it.
    QStringList taken;
    for (const model::ClusterRunId id : workbench_.clusterRuns(dataSet))
        if (const auto run = workbench_.clusterRun(id))
            taken << toQt(run->info().name);
    for (const Pending& p : pending_)
        if (p.dataSet == dataSet)
            taken << p.names;

    std::vector<algorithms::ClusterRunRequest> requests;
    QStringList names;
    for (const QString& spec : specs) {
        try {
            requests.push_back(algorithms::ClusterRunRequest::parse(spec.toStdString()));
        } catch (const model::Error& error) {
            Q_EMIT failed(tr("Run %1: %2").arg(spec, toQt(error.what())));
            return;
        }
        const QString name = toQt(requests.back().name);
        if (taken.contains(name) || names.contains(name)) {
            Q_EMIT failed(tr("Run %1: a run named '%2' exists already for %3 or is being "
                             "computed; give it another name=")
                              .arg(spec, name, toQt(target->displayName())));
            return;
        }
        names << name;
    }

    auto work = [trajectory = target->trajectory(), types = target->types(),
                 requests = std::move(requests),
                 options = algorithms::ClusterAnalysisOptions{observables.toStdString(), 0}](
                    model::ProgressToken& progress) {
        return algorithms::ClusterAnalysis::run(trajectory, types, requests, options, progress);
    };
    // The id is known only once the job is started; the callbacks find it through the
    // shared slot, and run on the GUI thread after start() has returned.
    auto job = std::make_shared<JobRunner::JobId>(0);
    *job = jobs_.start<RunResults>(
        tr("Clustering %1…").arg(names.join(QStringLiteral(", "))), this, std::move(work),
        [this, job](RunResults results) { deliver(*job, std::move(results)); },
        [this, job, specs](const QString& message) {
            forget(*job);
            Q_EMIT failed(tr("Clustering %1: %2").arg(specs.join(QStringLiteral(" ")), message));
        });
    pending_.push_back({*job, dataSet, names, origin, false});
    publishPendingNames(dataSet);
}

void ClusterAnalysisController::publishPendingNames(model::DataSetId dataSet) {
    QStringList names;
    for (const Pending& p : pending_)
        if (p.dataSet == dataSet)
            names << p.names;
    Q_EMIT pendingNamesChanged(dataSet, names);
}

void ClusterAnalysisController::deliver(JobRunner::JobId job, RunResults results) {
    const auto it = std::find_if(pending_.begin(), pending_.end(),
                                 [job](const Pending& p) { return p.job == job; });
    if (it == pending_.end())
        return;
    const model::DataSetId dataSet = it->dataSet;
    const Origin origin = it->origin;
    forget(job);
    if (workbench_.dataSet(dataSet) == nullptr)
        return; // closed while the job ran: nothing to show the runs with
    QStringList titles;
    const model::ClusterRunId activeBefore = workbench_.activeClusterRun();
    std::vector<model::ClusterRunId> added;
    for (auto& run : results) {
        const QString title = tr("%1 (%2)").arg(toQt(run->info().title), toQt(run->info().name));
        try {
            added.push_back(workbench_.addClusterRun(dataSet, std::move(run)));
            titles << title;
        } catch (const std::invalid_argument& error) {
            Q_EMIT failed(tr("Clustering result %1 was not kept: %2").arg(title, error.what()));
        }
    }
    // The runs show at once, unless the user has gone on to another data set meanwhile:
    // activating a run would pull them back to this one.
    if (!added.empty() && dataSet == workbench_.currentDataSetId())
        workbench_.setActiveClusterRun(added.front());
    if (!added.empty())
        Q_EMIT runsAdded(added, activeBefore, origin);
    if (!titles.isEmpty())
        Q_EMIT finished(dataSet, titles, origin);
}

void ClusterAnalysisController::forget(JobRunner::JobId job) {
    const auto it = std::find_if(pending_.begin(), pending_.end(),
                                 [job](const Pending& p) { return p.job == job; });
    if (it == pending_.end())
        return;
    const model::DataSetId dataSet = it->dataSet;
    pending_.erase(it);
    publishPendingNames(dataSet);
}

void ClusterAnalysisController::onJobCancelled(JobRunner::JobId job, const QString& label) {
    const auto it = std::find_if(pending_.begin(), pending_.end(),
                                 [job](const Pending& p) { return p.job == job; });
    if (it == pending_.end())
        return; // another controller's job
    const bool closed = it->dataSetClosed;
    forget(job);
    const QString what = QString(label).remove(QChar(0x2026)); // "Clustering x…"
    Q_EMIT cancelled(closed ? tr("%1 was cancelled: its data set was closed").arg(what)
                            : tr("%1 was cancelled").arg(what));
}

void ClusterAnalysisController::onDataSetRemoved(model::DataSetId dataSet) {
    for (Pending& p : pending_)
        if (p.dataSet == dataSet) {
            p.dataSetClosed = true;
            jobs_.cancel(p.job);
        }
}

} // namespace coalesce::app
