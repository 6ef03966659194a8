#pragma once
// Autosave and crash recovery of the session (ARCHITECTURE.md §9): every minute in which something
// the session keeps has changed, a copy of it goes to this process's autosave file in the
// application's data folder (autosave/autosave-PID.coalesce-session, results beside it). A
// normal close removes it; one left behind by a process that no longer runs is what a crash
// left, and the next start offers to restore it. The copy never changes which session file
// File ▸ Save writes. GUI thread only; the Workbench and SessionController must outlive it.

#include "app/SessionController.h"
#include "model/Workbench.h"

#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

namespace coalesce::app {

class SessionAutosave : public QObject {
    Q_OBJECT

public:
    static constexpr int kIntervalMs = 60'000;

    SessionAutosave(model::Workbench& workbench, SessionController& sessions,
                    QObject* parent = nullptr);

    // Something the session keeps changed that the Workbench does not signal (the camera,
    // the colouring, a View switch): the window says so.
    void markChanged() { changed_ = true; }
    // Writes the copy now when something changed since the last one and a data set is open;
    // the timer calls it.
    void saveIfChanged();
    // The window closed normally: this process's autosave goes, with the crashed ones it
    // restored.
    void discard();

    const QString& path() const { return path_; } // this process's autosave file
    static QString folder();
    // Autosaves of processes that no longer run, newest first.
    static QStringList orphans();
    // Removes an autosave file and its results folder.
    static void remove(const QString& autosave);
    // An orphan restored here: removed with this process's own autosave.
    void adopt(const QString& orphan) { adopted_ << orphan; }

private:
    model::Workbench& workbench_;
    SessionController& sessions_;
    QTimer timer_;
    QString path_;
    QStringList adopted_;
    bool changed_ = false;
};

} // namespace coalesce::app
