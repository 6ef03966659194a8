#pragma once
// Whether a dock's contents are in sight, for work that waits while they are not (the diagram's
// layout; ARCHITECTURE.md §7). QDockWidget::visibilityChanged misses a dock that comes into
// view by the layout alone: taken out of a tab group (beside another dock) it is moved, not
// shown, and on a Show Qt judges by the geometry it had before. So this watches the dock's
// show, hide, move and resize and says when the answer changes. GUI thread; a child of the dock.

#include <QObject>

class QDockWidget;

namespace coalesce::app {

class DockExposure : public QObject {
    Q_OBJECT
public:
    explicit DockExposure(QDockWidget& dock);
    bool isExposed() const { return exposed_; }

Q_SIGNALS:
    void exposedChanged(bool exposed);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void update();

    QDockWidget& dock_;
    bool exposed_ = false;
};

} // namespace coalesce::app
