#include "app/SessionAutosave.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>
#include <QStandardPaths>
#include <algorithm>
#include <cerrno>
#include <csignal>

namespace coalesce::app {
namespace {

const QString kPrefix = QStringLiteral("autosave-");

// Whether a process with this id runs (and may still be writing its autosave).
bool processRuns(qint64 pid) {
    return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}

} // namespace

SessionAutosave::SessionAutosave(model::Workbench& workbench, SessionController& sessions,
                                 QObject* parent)
    : QObject(parent), workbench_(workbench), sessions_(sessions),
      path_(QDir(folder()).filePath(QStringLiteral("%1%2.%3")
                                        .arg(kPrefix)
                                        .arg(QCoreApplication::applicationPid())
                                        .arg(SessionController::fileSuffix()))) {
    for (const auto signal :
         {&model::Workbench::dataSetAdded, &model::Workbench::dataSetRemoved,
          &model::Workbench::currentDataSetChanged, &model::Workbench::comparisonChanged})
        connect(&workbench_, signal, this, &SessionAutosave::markChanged);
    for (const auto signal :
         {&model::Workbench::clusterRunAdded, &model::Workbench::clusterRunRemoved})
        connect(&workbench_, signal, this, &SessionAutosave::markChanged);
    connect(&workbench_, &model::Workbench::activeClusterRunChanged, this,
            &SessionAutosave::markChanged);
    connect(&workbench_, &model::Workbench::selectionChanged, this, &SessionAutosave::markChanged);
    connect(&workbench_, &model::Workbench::currentFrameChanged, this,
            &SessionAutosave::markChanged);
    connect(&timer_, &QTimer::timeout, this, &SessionAutosave::saveIfChanged);
    timer_.start(kIntervalMs);
}

QString SessionAutosave::folder() {
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
        .filePath(QStringLiteral("autosave"));
}

void SessionAutosave::saveIfChanged() {
    if (!changed_ || workbench_.dataSets().empty())
        return;
    changed_ = false;
    QDir().mkpath(folder());
    sessions_.save(path_, SessionController::SaveMode::Copy);
}

void SessionAutosave::discard() {
    timer_.stop();
    remove(path_);
    for (const QString& orphan : adopted_)
        remove(orphan);
    adopted_.clear();
}

QStringList SessionAutosave::orphans() {
    const QRegularExpression name(
        QStringLiteral("^%1(\\d+)\\.%2$").arg(kPrefix, SessionController::fileSuffix()));
    QFileInfoList files = QDir(folder()).entryInfoList(
        {kPrefix + QStringLiteral("*.") + SessionController::fileSuffix()}, QDir::Files);
    std::sort(files.begin(), files.end(), [](const QFileInfo& a, const QFileInfo& b) {
        return a.lastModified() > b.lastModified();
    });
    QStringList out;
    for (const QFileInfo& file : files) {
        const QRegularExpressionMatch match = name.match(file.fileName());
        if (match.hasMatch() && !processRuns(match.captured(1).toLongLong()))
            out << file.absoluteFilePath();
    }
    return out;
}

void SessionAutosave::remove(const QString& autosave) {
    QFile::remove(autosave);
    const QFileInfo file(autosave);
    QDir(file.absoluteDir().filePath(file.completeBaseName() + QStringLiteral(".coalesce-cache")))
        .removeRecursively();
}

} // namespace coalesce::app
