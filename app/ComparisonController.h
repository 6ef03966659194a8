#pragma once
// Compares the current data set's compared runs (its model::ComparisonSetup) over every frame as
// a background job (algorithms/RunComparison.h, ARCHITECTURE.md §7) whenever the set-up, its
// runs or the current data set change; a newer request cancels the job still running, and a
// result that is out of date when it arrives is dropped. GUI thread only; the Workbench and the
// JobRunner must outlive it.

#include "app/JobRunner.h"
#include "model/Workbench.h"
#include "model/data/RunComparison.h"

#include <QObject>
#include <QString>
#include <memory>
#include <vector>

namespace coalesce::app {

class ComparisonController : public QObject {
    Q_OBJECT

public:
    ComparisonController(model::Workbench& workbench, JobRunner& jobs, QObject* parent = nullptr);

    // Whether a comparison is being computed.
    bool isComputing() const { return job_ != 0; }

Q_SIGNALS:
    // The comparison of `runs` (the set-up's, top to bottom) of data set `dataSet`; null with no
    // runs when fewer than two are compared or no data set is open.
    void comparisonReady(coalesce::model::DataSetId dataSet,
                         const std::vector<coalesce::model::ClusterRunId>& runs,
                         std::shared_ptr<const coalesce::model::RunComparison> comparison);
    // A job started (true) or ended, done or cancelled (false).
    void computingChanged(bool computing);
    void failed(const QString& message);

private:
    // What a result depends on; the same again starts nothing.
    struct Request {
        model::DataSetId dataSet = model::kNoDataSet;
        std::vector<model::ClusterRunId> runs;
        std::vector<const model::ClusterRun*> data;
        bool operator==(const Request&) const = default;
    };
    void refresh();
    void setJob(JobRunner::JobId job);

    model::Workbench& workbench_;
    JobRunner& jobs_;
    JobRunner::JobId job_ = 0;
    Request requested_;
};

} // namespace coalesce::app
