#include "app/ComparisonController.h"

#include "algorithms/RunComparison.h"

namespace coalesce::app {

ComparisonController::ComparisonController(model::Workbench& workbench, JobRunner& jobs,
                                           QObject* parent)
    : QObject(parent), workbench_(workbench), jobs_(jobs) {
    connect(&workbench_, &model::Workbench::comparisonChanged, this, [this](model::DataSetId id) {
        if (id == workbench_.currentDataSetId())
            refresh();
    });
    connect(&workbench_, &model::Workbench::currentDataSetChanged, this,
            &ComparisonController::refresh);
    connect(&jobs_, &JobRunner::jobCancelled, this, [this](JobRunner::JobId id) {
        if (id != job_)
            return;
        setJob(0);
        requested_ = {}; // cancelled from the status bar: the next change computes again
    });
    refresh();
}

void ComparisonController::setJob(JobRunner::JobId job) {
    const bool was = job_ != 0;
    job_ = job;
    if (was != (job_ != 0))
        Q_EMIT computingChanged(job_ != 0);
}

void ComparisonController::refresh() {
    Request request;
    request.dataSet = workbench_.currentDataSetId();
    const model::ComparisonSetup setup = workbench_.comparison(request.dataSet);
    std::vector<std::shared_ptr<const model::ClusterRun>> runs;
    if (setup.compares())
        for (const model::ClusterRunId id : setup.runs) {
            runs.push_back(workbench_.clusterRun(id));
            request.runs.push_back(id);
            request.data.push_back(runs.back().get());
        }
    if (request == requested_)
        return;
    requested_ = request;
    jobs_.cancel(job_);
    setJob(0);
    if (runs.empty()) {
        Q_EMIT comparisonReady(request.dataSet, {}, nullptr);
        return;
    }
    const QString label = tr("Comparing %1 runs").arg(runs.size());
    setJob(jobs_.start<std::shared_ptr<const model::RunComparison>>(
        label, this,
        [runs](model::ProgressToken& progress) {
            std::vector<const model::ClusterRun*> data;
            for (const auto& run : runs)
                data.push_back(run.get());
            return std::make_shared<const model::RunComparison>(
                algorithms::compareRuns(data, progress));
        },
        [this, request](std::shared_ptr<const model::RunComparison> comparison) {
            setJob(0);
            if (request == requested_)
                Q_EMIT comparisonReady(request.dataSet, request.runs, std::move(comparison));
        },
        [this](const QString& message) {
            setJob(0);
            requested_ = {}; // the same set-up again should try again
            Q_EMIT failed(message);
        }));
}

} // namespace coalesce::app
