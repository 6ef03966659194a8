#include "app/ViewSettingsActions.h"

#include "app/EditHistory.h"
#include "views/ParticleView.h"

#include <QAction>
#include <QCoreApplication>
#include <QSignalBlocker>

namespace coalesce::app {

ViewSettingsActions::ViewSettingsActions(views::ParticleView& view, EditHistory& edits,
                                         QObject* parent)
    : QObject(parent), view_(view) {
    for (const model::ViewSettingDescriptor& d : model::viewSettingDescriptors()) {
        const auto* field = std::get_if<bool model::ViewSettings::*>(&d.field);
        if (!field)
            continue; // numbers and modes have their own dialogs and menus
        auto* action = new QAction(QCoreApplication::translate("ViewSettings", d.label), this);
        action->setObjectName(QString::fromUtf8(d.key) + QStringLiteral("Action"));
        action->setCheckable(true);
        action->setStatusTip(QCoreApplication::translate("ViewSettings", d.tip));
        // One place for every switch: each toggle is an undoable step of its own.
        connect(action, &QAction::toggled, this, [this, &edits, action, member = *field](bool on) {
            model::ViewSettings settings = view_.viewSettings();
            settings.*member = on;
            edits.setViewSettings(action->text().remove(QLatin1Char('&')), settings);
        });
        actions_.push_back(action);
        fields_.push_back(*field);
    }
    showSettings();
    connect(&view_, &views::ParticleView::viewSettingsChanged, this,
            &ViewSettingsActions::showSettings);
}

QAction* ViewSettingsActions::action(std::string_view key) const {
    const QString name = QString::fromUtf8(key.data(), qsizetype(key.size())) + "Action";
    for (QAction* action : actions_)
        if (action->objectName() == name)
            return action;
    return nullptr;
}

void ViewSettingsActions::showSettings() {
    const model::ViewSettings& settings = view_.viewSettings();
    for (std::size_t i = 0; i < actions_.size(); ++i) {
        // The view has the setting already: toggled() would only set it again.
        const QSignalBlocker blocker(actions_[i]);
        actions_[i]->setChecked(settings.*fields_[i]);
    }
}

} // namespace coalesce::app
