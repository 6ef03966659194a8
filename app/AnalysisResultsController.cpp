#include "app/AnalysisResultsController.h"

#include "app/ClusterAnalysisController.h"
#include "app/NativePath.h"
#include "app/OpenController.h"
#include "model/data/Error.h"

#include <QFileInfo>
#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <utility>

namespace coalesce::app {
namespace {

QString toQt(const std::string& text) {
    return QString::fromStdString(text);
}

// The run is immutable and its name is part of it: a new name means a copy (of memory only,
// nothing is parsed or checked again).
std::shared_ptr<const model::ClusterRun> renamed(const model::ClusterRun& run, std::string name) {
    model::ClusterRunInfo info = run.info();
    info.name = std::move(name);
    std::vector<model::ClusterProperties> properties;
    properties.reserve(run.frameCount());
    for (std::size_t f = 0; f < run.frameCount(); ++f)
        properties.push_back(run.properties(f));
    return std::make_shared<const model::ClusterRun>(
        std::move(info), run.timesteps(), run.labels(), std::move(properties), run.tracks(),
        run.flowGroups(), run.flowGroupPositions(), run.observables());
}

QString describe(const model::ClusterRunInfo& info) {
    return QStringLiteral("%1 (%2)").arg(toQt(info.title), toQt(info.name));
}

} // namespace

AnalysisResultsController::AnalysisResultsController(model::Workbench& workbench, JobRunner& jobs,
                                                     OpenController& opener,
                                                     ClusterAnalysisController& analysis,
                                                     QObject* parent)
    : QObject(parent), workbench_(workbench), jobs_(jobs), opener_(opener), analysis_(analysis) {
    connect(&opener_, &OpenController::opened, this, &AnalysisResultsController::onOpened);
    connect(&opener_, &OpenController::alreadyOpen, this, &AnalysisResultsController::onOpened);
    connect(&opener_, &OpenController::failed, this, [this](const QString& path, const QString&) {
        onOpenEnded(path, tr("could not be opened"));
    });
    connect(&opener_, &OpenController::cancelled, this,
            [this](const QString& path) { onOpenEnded(path, tr("was not opened (cancelled)")); });
}

QString AnalysisResultsController::fileSuffix() {
    return QStringLiteral("coalesce-run");
}

bool AnalysisResultsController::isResultsFile(const QString& path) {
    return path.endsWith(QLatin1Char('.') + fileSuffix(), Qt::CaseInsensitive);
}

void AnalysisResultsController::open(const QStringList& paths) {
    for (const QString& path : paths) {
        const std::string native = toNativePath(path);
        jobs_.start<model::io::ClusterRunFileContents>(
            tr("Reading %1").arg(QFileInfo(path).fileName()), this,
            [native](model::ProgressToken&) { return model::io::readClusterRunFile(native); },
            [this, path](model::io::ClusterRunFileContents contents) {
                place({path, std::move(contents)});
            },
            [this, path](const QString& message) {
                Q_EMIT failed(message);
                Q_EMIT unreadable(path);
            });
    }
}

void AnalysisResultsController::place(Loaded loaded) {
    const model::io::TrajectoryStamp& stamp = loaded.contents.stamp;
    const QString trajectory = fromNativePath(stamp.absolutePath);
    if (const model::DataSetId open = opener_.openDataSet(trajectory); open != model::kNoDataSet) {
        placeOn(std::move(loaded), open);
        return;
    }
    model::io::TrajectoryStamp now;
    try {
        // Its frames are counted only once it is opened; placeOn() checks them then.
        now = model::io::stampOf(stamp.absolutePath, stamp.frameCount);
    } catch (const model::Error& error) {
        // Gone (or unreadable): the results can only be recomputed on what is open.
        const model::DataSet* current = workbench_.currentDataSet();
        if (current == nullptr) {
            Q_EMIT failed(tr("The results in %1 were not opened: they were computed for %2, "
                             "which cannot be read now (%3). Open a trajectory to recompute "
                             "them on.")
                              .arg(loaded.file, toQt(stamp.path), toQt(error.what())));
            return;
        }
        try {
            const std::string mismatch = stamp.describeMismatch(stampOf(current->id()));
            offer(std::move(loaded), tr("%1 (%2)").arg(toQt(mismatch), toQt(error.what())),
                  current->id(), {});
        } catch (const model::Error& currentError) {
            Q_EMIT failed(toQt(currentError.what()));
        }
        return;
    }
    const std::string mismatch = stamp.describeMismatch(now);
    if (mismatch.empty())
        openThen(std::move(loaded), trajectory, false);
    else
        offer(std::move(loaded), toQt(mismatch), model::kNoDataSet, trajectory);
}

void AnalysisResultsController::placeOn(Loaded loaded, model::DataSetId dataSet) {
    std::string mismatch;
    try {
        mismatch = loaded.contents.stamp.describeMismatch(stampOf(dataSet));
    } catch (const model::Error& error) {
        Q_EMIT failed(toQt(error.what()));
        return;
    }
    if (mismatch.empty())
        add(loaded, dataSet);
    else
        offer(std::move(loaded), toQt(mismatch), dataSet, {});
}

void AnalysisResultsController::add(const Loaded& loaded, model::DataSetId dataSet) {
    std::shared_ptr<const model::ClusterRun> run = loaded.contents.run;
    const std::string& stored = run->info().name;
    const std::string name = workbench_.freeClusterRunName(dataSet, stored);
    if (name != stored)
        run = renamed(*run, name);
    model::ClusterRunId id = model::kNoClusterRun;
    try {
        id = workbench_.addClusterRun(dataSet, run);
    } catch (const std::invalid_argument& error) {
        Q_EMIT failed(tr("The results in %1 were not added: %2").arg(loaded.file, error.what()));
        return;
    }
    workbench_.setActiveClusterRun(id);
    QString message = tr("Opened results %1: %2 on %3")
                          .arg(loaded.file, describe(run->info()),
                               toQt(workbench_.dataSet(dataSet)->displayName()));
    if (name != stored)
        message +=
            tr(", renamed from '%1', which another run of this data set has").arg(toQt(stored));
    Q_EMIT added(loaded.file, id, message);
}

void AnalysisResultsController::recompute(const Loaded& loaded, model::DataSetId dataSet) {
    const model::DataSet* target = workbench_.dataSet(dataSet);
    if (target == nullptr) {
        Q_EMIT failed(tr("The results in %1 were not recomputed: their data set was closed")
                          .arg(loaded.file));
        return;
    }
    model::ClusterRunInfo info = loaded.contents.run->info();
    info.name = workbench_.freeClusterRunName(dataSet, info.name);
    const QString spec = toQt(info.spec());
    Q_EMIT note(tr("Recomputing %1 from %2 on %3: %4")
                    .arg(describe(info), loaded.file, toQt(target->displayName()), spec));
    analysis_.runs(dataSet, {spec}, toQt(info.observableParameters));
}

void AnalysisResultsController::offer(Loaded loaded, const QString& mismatch,
                                      model::DataSetId dataSet, const QString& trajectoryToOpen) {
    const int id = nextOffer_++;
    const QString target = dataSet != model::kNoDataSet
                               ? toQt(workbench_.dataSet(dataSet)->displayName())
                               : tr("%1 as it is now").arg(trajectoryToOpen);
    const QString message = tr("The results in %1 were not opened: %2.").arg(loaded.file, mismatch);
    const QString question =
        tr("Recompute %1 on %2?").arg(describe(loaded.contents.run->info()), target);
    offers_.push_back({id, std::move(loaded), dataSet, trajectoryToOpen});
    Q_EMIT recomputeOffered(id, message, question);
}

void AnalysisResultsController::acceptOffer(int offer) {
    const auto it = std::find_if(offers_.begin(), offers_.end(),
                                 [offer](const Offer& o) { return o.id == offer; });
    if (it == offers_.end())
        return;
    Offer taken = std::move(*it);
    offers_.erase(it);
    if (taken.trajectoryToOpen.isEmpty())
        recompute(taken.loaded, taken.dataSet);
    else
        openThen(std::move(taken.loaded), taken.trajectoryToOpen, true);
}

void AnalysisResultsController::declineOffer(int offer) {
    const auto it = std::find_if(offers_.begin(), offers_.end(),
                                 [offer](const Offer& o) { return o.id == offer; });
    if (it == offers_.end())
        return;
    Q_EMIT note(tr("The results in %1 were not opened, nor recomputed").arg(it->loaded.file));
    offers_.erase(it);
}

void AnalysisResultsController::openThen(Loaded loaded, const QString& trajectory, bool recompute) {
    // Before open(): it answers at once when the file is open already.
    waiting_.push_back({std::move(loaded), OpenController::canonicalPath(trajectory), recompute});
    opener_.open({trajectory});
}

void AnalysisResultsController::onOpened(const QString& path, model::DataSetId dataSet) {
    const QString key = OpenController::canonicalPath(path);
    const auto ready = std::stable_partition(
        waiting_.begin(), waiting_.end(), [&key](const Waiting& w) { return w.trajectory != key; });
    std::vector<Waiting> now(std::make_move_iterator(ready),
                             std::make_move_iterator(waiting_.end()));
    waiting_.erase(ready, waiting_.end());
    for (Waiting& w : now) {
        if (w.recompute)
            recompute(w.loaded, dataSet);
        else
            placeOn(std::move(w.loaded), dataSet);
    }
}

void AnalysisResultsController::onOpenEnded(const QString& path, const QString& reason) {
    const QString key = OpenController::canonicalPath(path);
    for (auto it = waiting_.begin(); it != waiting_.end();)
        if (it->trajectory == key) {
            Q_EMIT note(tr("The results in %1 were not opened: their trajectory %2 %3")
                            .arg(it->loaded.file, path, reason));
            it = waiting_.erase(it);
        } else
            ++it;
}

void AnalysisResultsController::save(model::ClusterRunId runId, const QString& path,
                                     Report report) {
    const std::shared_ptr<const model::ClusterRun> run = workbench_.clusterRun(runId);
    if (run == nullptr) {
        Q_EMIT failed(tr("No cluster run is active: there is nothing to save."));
        return;
    }
    model::io::TrajectoryStamp stamp;
    try {
        stamp = stampOf(workbench_.dataSetOfClusterRun(runId));
    } catch (const model::Error& error) {
        Q_EMIT failed(toQt(error.what()));
        return;
    }
    const std::string native = toNativePath(path);
    const QString what = describe(run->info());
    jobs_.start<std::uintmax_t>(
        tr("Saving %1").arg(toQt(run->info().name)), this,
        [run, stamp, native](model::ProgressToken&) {
            model::io::writeClusterRunFile(*run, stamp, native);
            return std::filesystem::file_size(native);
        },
        [this, path, what, report](std::uintmax_t bytes) {
            if (report == Report::All)
                Q_EMIT saved(path, tr("Saved %1 to %2 (%3 bytes)").arg(what, path).arg(bytes));
        },
        [this](const QString& message) { Q_EMIT failed(message); });
}

model::io::TrajectoryStamp AnalysisResultsController::stampOf(model::DataSetId dataSet) const {
    if (const model::io::TrajectoryStamp* stamp = opener_.stampAtOpen(dataSet))
        return *stamp;
    // A data set that came into the Workbench another way: its file as it is now is the best
    // that is known.
    const model::DataSet* target = workbench_.dataSet(dataSet);
    if (target == nullptr)
        throw model::Error("the data set is no longer open");
    return model::io::stampOf(target->trajectory().path, target->frameCount());
}

} // namespace coalesce::app
