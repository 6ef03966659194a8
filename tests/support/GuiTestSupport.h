#pragma once
// What the GUI tests share: the messages the main window's log holds, and dropping files on a
// window the way a file manager does (drag enter, then drop).

#include "views/LogPanel.h"

#include <QApplication>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QList>
#include <QMimeData>
#include <QStringList>
#include <QUrl>
#include <QWidget>

namespace coalesce::tests {

// The log's messages with this severity that contain `text` (all of them for an empty text).
inline QStringList loggedMessages(const views::LogPanel& log, views::LogPanel::Severity severity,
                                  const QString& text) {
    QStringList found;
    for (int row = 0; row < log.entryCount(); ++row)
        if (log.entrySeverity(row) == severity && log.entryMessage(row).contains(text))
            found << log.entryMessage(row);
    return found;
}

// Drags `paths` onto the middle of `window` and drops them; false when the window refuses the
// drag or the drop.
inline bool dropFiles(QWidget& window, const QStringList& paths) {
    QMimeData mime;
    QList<QUrl> urls;
    for (const QString& path : paths)
        urls << QUrl::fromLocalFile(path);
    mime.setUrls(urls);
    const QPoint centre = window.rect().center();
    QDragEnterEvent enter(centre, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&window, &enter);
    if (!enter.isAccepted())
        return false;
    QDropEvent drop(QPointF(centre), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&window, &drop);
    return drop.isAccepted();
}

} // namespace coalesce::tests
