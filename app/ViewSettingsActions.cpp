#include "app/ViewSettingsActions.h"

#include "app/EditHistory.h"
#include "views/ParticleView.h"

#include <QAction>
#include <QColorDialog>
#include <QCoreApplication>
#include <QIcon>
#include <QPixmap>
#include <QSignalBlocker>

namespace coalesce::app {
namespace {

QColor toQColor(const glm::vec3& c) {
    return QColor::fromRgbF(c.r, c.g, c.b);
}

} // namespace

ViewSettingsActions::ViewSettingsActions(views::ParticleView& view, EditHistory& edits,
                                         QObject* parent)
    : QObject(parent), view_(view), edits_(edits) {
    for (const model::ViewSettingDescriptor& d : model::viewSettingDescriptors()) {
        const auto* toggle = std::get_if<bool model::ViewSettings::*>(&d.field);
        const auto* colour = std::get_if<glm::vec3 model::ViewSettings::*>(&d.field);
        if (!toggle && !colour)
            continue; // numbers and modes have their own dialogs and menus
        auto* action = new QAction(QCoreApplication::translate("ViewSettings", d.label), this);
        action->setObjectName(QString::fromUtf8(d.key) + QStringLiteral("Action"));
        action->setStatusTip(QCoreApplication::translate("ViewSettings", d.tip));
        // The step's name: the entry's text without its mnemonic and ellipsis.
        const QString name = action->text().remove(QLatin1Char('&')).remove(QChar(0x2026));
        if (colour) {
            connect(action, &QAction::triggered, this,
                    [this, name, member = *colour] { chooseColour(name, member); });
            colourActions_.push_back(action);
            colourFields_.push_back(*colour);
            continue;
        }
        action->setCheckable(true);
        // One place for every switch: each toggle is an undoable step of its own.
        connect(action, &QAction::toggled, this, [this, name, member = *toggle](bool on) {
            model::ViewSettings settings = view_.viewSettings();
            settings.*member = on;
            edits_.setViewSettings(name, settings);
        });
        actions_.push_back(action);
        fields_.push_back(*toggle);
    }
    showSettings();
    connect(&view_, &views::ParticleView::viewSettingsChanged, this,
            &ViewSettingsActions::showSettings);
}

QAction* ViewSettingsActions::action(std::string_view key) const {
    const QString name = QString::fromUtf8(key.data(), qsizetype(key.size())) + "Action";
    for (const auto* list : {&actions_, &colourActions_})
        for (QAction* action : *list)
            if (action->objectName() == name)
                return action;
    return nullptr;
}

void ViewSettingsActions::chooseColour(const QString& name,
                                       glm::vec3 model::ViewSettings::*member) {
    // Not modal: the view keeps drawing behind it. The chosen colour is one step.
    auto* dialog = new QColorDialog(toQColor(view_.viewSettings().*member), &view_);
    dialog->setObjectName(QStringLiteral("viewColourDialog"));
    dialog->setWindowTitle(name);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QColorDialog::colorSelected, this, [this, name, member](const QColor& c) {
        model::ViewSettings settings = view_.viewSettings();
        settings.*member = {float(c.redF()), float(c.greenF()), float(c.blueF())};
        edits_.setViewSettings(name, settings);
    });
    dialog->open();
}

void ViewSettingsActions::showSettings() {
    const model::ViewSettings& settings = view_.viewSettings();
    for (std::size_t i = 0; i < actions_.size(); ++i) {
        // The view has the setting already: toggled() would only set it again.
        const QSignalBlocker blocker(actions_[i]);
        actions_[i]->setChecked(settings.*fields_[i]);
    }
    for (std::size_t i = 0; i < colourActions_.size(); ++i) {
        QPixmap swatch(16, 16);
        swatch.fill(toQColor(settings.*colourFields_[i]));
        colourActions_[i]->setIcon(QIcon(swatch));
    }
}

} // namespace coalesce::app
