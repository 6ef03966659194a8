#pragma once
// Runs cluster criteria for the GUI: turns the criteria panel's specs into one background
// job computing every run over a data set's trajectory, then adds the runs to the Workbench
// on the GUI thread. A sweep spec (model/RunSpecSweep) is all its runs in that one job; they
// are named uniquely and become the data set's comparison, in sweep order (§7). Results of a data
// set closed meanwhile are dropped (its job cancelled). GUI thread only; references the Workbench
// and JobRunner, which must outlive it.

#include "app/JobRunner.h"
#include "model/DataSet.h"
#include "model/Workbench.h"
#include "views/ClusterRunPanel.h"

#include <QObject>
#include <QString>
#include <QStringList>
#include <vector>

namespace coalesce::app {

class ClusterAnalysisController : public QObject {
    Q_OBJECT

public:
    ClusterAnalysisController(model::Workbench& workbench, JobRunner& jobs,
                              QObject* parent = nullptr);

    // Offers the registered criteria in `panel`, with the parser's check of each spec.
    static void offerCriteria(views::ClusterRunPanel& panel);
    // The title a spec's run will get, or the parser's reason it cannot run.
    static views::ClusterRunPanel::SpecCheck check(const QString& spec);

    // Who asked for runs: the user (new runs, which the window may show at once), or a
    // session or results file bringing back runs it had (the window shows what that says).
    enum class Origin { User, Restore };

    // Starts one job computing every run of `specs` on `dataSet`, with the observables'
    // parameters `observables` ("key=value,...", empty: defaults). Starts nothing and
    // reports failed() when a spec does not parse or a name is taken by a run of the data
    // set, by a run still being computed for it or by another spec; a sweep's run takes the
    // Workbench's next free name for its own instead.
    void runs(model::DataSetId dataSet, const QStringList& specs, const QString& observables = {},
              Origin origin = Origin::Restore);

Q_SIGNALS:
    // The runs are in the Workbench; `titles` as "title (name)", in the order asked for.
    void finished(coalesce::model::DataSetId dataSet, const QStringList& titles,
                  coalesce::app::ClusterAnalysisController::Origin origin);
    // `message` is Error::what() of the failure, unchanged, after the spec it concerns.
    void failed(const QString& message);
    // A sentence for the log: the job was cancelled, by the user or by closing its data set.
    void cancelled(const QString& message);
    // The runs one job added (in the Workbench now), the run that was active and the data
    // set's comparison set-up before them (a sweep's runs replace its runs).
    void runsAdded(const std::vector<coalesce::model::ClusterRunId>& runs,
                   coalesce::model::ClusterRunId activeBefore,
                   const coalesce::model::ComparisonSetup& comparisonBefore,
                   coalesce::app::ClusterAnalysisController::Origin origin);
    // The names of the runs being computed for `dataSet` changed (empty: none are).
    void pendingNamesChanged(coalesce::model::DataSetId dataSet, const QStringList& names);

private:
    struct Pending {
        JobRunner::JobId job = 0;
        model::DataSetId dataSet = model::kNoDataSet;
        QStringList names;
        std::vector<bool> swept; // per run: from a sweep spec, to be compared
        Origin origin = Origin::Restore;
        bool dataSetClosed = false;
    };

    // Runs the job's results into the Workbench; drops them when the data set is gone.
    void deliver(JobRunner::JobId job,
                 std::vector<std::shared_ptr<const model::ClusterRun>> results);
    void forget(JobRunner::JobId job);
    void publishPendingNames(model::DataSetId dataSet);
    void onJobCancelled(JobRunner::JobId job, const QString& label);
    void onDataSetRemoved(model::DataSetId dataSet);

    model::Workbench& workbench_;
    JobRunner& jobs_;
    std::vector<Pending> pending_;
};

} // namespace coalesce::app
