#pragma once
// Opens and saves cluster-run results files (*.coalesce-run, ARCHITECTURE.md §9) for the GUI,
// reading and writing as background jobs. A run is shown only on the trajectory it was computed
// from, in the same state (size, mtime, frames), opening that file first when it is not open;
// results of a missing or changed file are never shown: the user is offered a recomputation of the
// same run instead. A run whose name is taken in its data set is added as a renamed copy (NAME-2,
// ...). GUI thread only; the Workbench, JobRunner and both controllers must outlive it.

#include "app/JobRunner.h"
#include "model/DataSet.h"
#include "model/Workbench.h"
#include "model/io/ClusterRunFile.h"

#include <QObject>
#include <QString>
#include <QStringList>
#include <memory>
#include <vector>

namespace coalesce::app {

class ClusterAnalysisController;
class OpenController;

class AnalysisResultsController : public QObject {
    Q_OBJECT

public:
    AnalysisResultsController(model::Workbench& workbench, JobRunner& jobs, OpenController& opener,
                              ClusterAnalysisController& analysis, QObject* parent = nullptr);

    // Results files are told from trajectories by their suffix, as the file dialog filters.
    static bool isResultsFile(const QString& path);
    static QString fileSuffix(); // "coalesce-run", without the dot

    // Starts one reading job per file; each run then goes where the class comment says.
    void open(const QStringList& paths);
    // Writes `run` with the stamp its trajectory had when opened (the state the run was
    // computed on) to `path`, atomically, as a job; saved() follows unless only failures are
    // to be reported (the autosave's copies).
    enum class Report { All, Failures };
    void save(model::ClusterRunId run, const QString& path, Report report = Report::All);

    // The trajectory's state the data set's runs were computed on (when it was opened here,
    // else as it is now); throws Error when the file cannot be inspected.
    model::io::TrajectoryStamp stampOf(model::DataSetId dataSet) const;

    // Answers an offer made by recomputeOffered(): recompute the run (opening its trajectory
    // first when the offer says so), or forget it.
    void acceptOffer(int offer);
    void declineOffer(int offer);

Q_SIGNALS:
    // A run from `file` is in the Workbench and active; `message` says which, on what.
    void added(const QString& file, coalesce::model::ClusterRunId run, const QString& message);
    // The run in `file` does not belong to the trajectory as it is now. `message` names both
    // states (TrajectoryStamp::describeMismatch); `question` asks whether to recompute.
    void recomputeOffered(int offer, const QString& message, const QString& question);
    void saved(const QString& path, const QString& message);
    // Reading, writing or placing a file failed; the reader's or writer's message, unchanged,
    // names the file.
    void failed(const QString& message);
    // Follows failed() when `file` itself could not be read (missing, damaged, newer).
    void unreadable(const QString& file);
    // A sentence for the log that needs no answer (a recomputation started, an offer declined).
    void note(const QString& message);

private:
    struct Loaded {
        QString file; // the results file, as the user named it
        model::io::ClusterRunFileContents contents;
    };
    // Results whose trajectory is being opened: `recompute` once it is, else add if it
    // still matches.
    struct Waiting {
        Loaded loaded;
        QString trajectory; // canonical path of the file being opened
        bool recompute = false;
    };
    struct Offer {
        int id = 0;
        Loaded loaded;
        model::DataSetId dataSet = model::kNoDataSet; // recompute on this open data set, or
        QString trajectoryToOpen;                     // on this file once opened
    };

    void place(Loaded loaded);
    void placeOn(Loaded loaded, model::DataSetId dataSet);
    void add(const Loaded& loaded, model::DataSetId dataSet);
    void recompute(const Loaded& loaded, model::DataSetId dataSet);
    void offer(Loaded loaded, const QString& mismatch, model::DataSetId dataSet,
               const QString& trajectoryToOpen);
    void openThen(Loaded loaded, const QString& trajectory, bool recompute);
    void onOpened(const QString& path, model::DataSetId dataSet);
    void onOpenEnded(const QString& path, const QString& reason);
    model::Workbench& workbench_;
    JobRunner& jobs_;
    OpenController& opener_;
    ClusterAnalysisController& analysis_;
    std::vector<Waiting> waiting_;
    std::vector<Offer> offers_;
    int nextOffer_ = 1;
};

} // namespace coalesce::app
