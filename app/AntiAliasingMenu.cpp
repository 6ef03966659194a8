#include "app/AntiAliasingMenu.h"

#include "app/EditHistory.h"

#include <QAction>
#include <QActionGroup>

namespace coalesce::app {

AntiAliasingMenu::AntiAliasingMenu(views::ParticleView& view, EditHistory& edits, QWidget* parent)
    : QMenu(tr("Anti-&Aliasing"), parent) {
    setObjectName("antiAliasingMenu");
    using views::AntiAliasing;
    const struct {
        AntiAliasing mode;
        QString text;
        QString tip;
        const char* name;
    } entries[] = {
        {AntiAliasing::Msaa, tr("&Multisampling (MSAA 4×)"),
         tr("Smooth edges from four samples per pixel: the most exact"), "antiAliasingMsaaAction"},
        {AntiAliasing::Fxaa, tr("&FXAA"),
         tr("One sample per pixel, edges smoothed afterwards from the colours: less work "
            "per pixel"),
         "antiAliasingFxaaAction"},
        {AntiAliasing::None, tr("&None"), tr("One sample per pixel, hard edges"),
         "antiAliasingNoneAction"},
    };
    auto* group = new QActionGroup(this);
    for (const auto& entry : entries) {
        QAction* action = addAction(entry.text);
        action->setObjectName(entry.name);
        action->setStatusTip(entry.tip);
        action->setCheckable(true);
        group->addAction(action);
        connect(action, &QAction::triggered, &view, [this, &view, &edits, mode = entry.mode] {
            model::ViewSettings settings = view.viewSettings();
            settings.antiAliasing = mode;
            edits.setViewSettings(tr("Anti-Aliasing"), settings);
        });
        // Also each time the menu opens: the view may change its mode on its own (it falls
        // back to multisampling when FXAA cannot run).
        const auto showMode = [&view, action, mode = entry.mode] {
            action->setChecked(view.antiAliasing() == mode);
        };
        showMode();
        connect(this, &QMenu::aboutToShow, action, showMode);
    }
}

} // namespace coalesce::app
