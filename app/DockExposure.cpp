#include "app/DockExposure.h"

#include <QDockWidget>
#include <QEvent>

namespace coalesce::app {

DockExposure::DockExposure(QDockWidget& dock) : QObject(&dock), dock_(dock) {
    dock_.installEventFilter(this);
    // A tab switch may emit this before or after it moves the docks: both are watched.
    connect(&dock_, &QDockWidget::visibilityChanged, this, &DockExposure::update);
    update();
}

bool DockExposure::eventFilter(QObject* watched, QEvent* event) {
    switch (event->type()) {
    case QEvent::Show:
    case QEvent::Hide:
    case QEvent::Move:
    case QEvent::Resize:
        update();
        break;
    default:
        break;
    }
    return QObject::eventFilter(watched, event);
}

void DockExposure::update() {
    // A dock behind another tab is moved out of its parent's area, not hidden.
    const bool exposed = dock_.isVisible() && !dock_.visibleRegion().isEmpty();
    if (exposed == exposed_)
        return;
    exposed_ = exposed;
    Q_EMIT exposedChanged(exposed);
}

} // namespace coalesce::app
