#pragma once
// The View menu's on/off entries, one checkable action per bool setting of the view settings
// table (model/ViewSettings.h), bound to the 3D view: toggling one is an undoable step changing
// the view's settings, and the check marks follow the view's settings however they change. GUI
// thread; the view and the history must outlive this.

#include "model/ViewSettings.h"

#include <QObject>
#include <string_view>
#include <vector>

class QAction;

namespace coalesce::views {
class ParticleView;
}

namespace coalesce::app {

class EditHistory;

class ViewSettingsActions : public QObject {
    Q_OBJECT
public:
    ViewSettingsActions(views::ParticleView& view, EditHistory& edits, QObject* parent);

    // In the table's order.
    const std::vector<QAction*>& actions() const { return actions_; }
    // The action of the setting with that key; nullptr when it has none.
    QAction* action(std::string_view key) const;

private:
    void showSettings(); // the check marks as the view's settings are

    views::ParticleView& view_;
    std::vector<QAction*> actions_;
    std::vector<bool model::ViewSettings::*> fields_; // per action
};

} // namespace coalesce::app
