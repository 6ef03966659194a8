#include "app/AntiAliasingMenu.h"

#include "app/EditHistory.h"

#include <QAction>
#include <QActionGroup>

namespace coalesce::app {

AntiAliasingMenu::AntiAliasingMenu(views::ParticleView& view, EditHistory& edits, QWidget* parent)
    : QMenu(tr("Anti-&Aliasing"), parent) {
    setObjectName("antiAliasingMenu");
    auto* group = new QActionGroup(this);
    for (const model::AntiAliasing mode : model::kAntiAliasingModes) {
        const model::AntiAliasingDescription entry = model::describe(mode);
        QAction* action = addAction(QString::fromUtf8(entry.label));
        action->setObjectName(entry.actionName);
        action->setStatusTip(QString::fromUtf8(entry.tip));
        action->setCheckable(true);
        group->addAction(action);
        connect(action, &QAction::triggered, &view, [this, &view, &edits, mode] {
            model::ViewSettings settings = view.viewSettings();
            settings.antiAliasing = mode;
            edits.setViewSettings(tr("Anti-Aliasing"), settings);
        });
        // Also each time the menu opens: the view may change its mode on its own (it falls
        // back to multisampling when FXAA cannot run).
        const auto showMode = [&view, action, mode] {
            action->setChecked(view.antiAliasing() == mode);
        };
        showMode();
        connect(this, &QMenu::aboutToShow, action, showMode);
    }
}

} // namespace coalesce::app
