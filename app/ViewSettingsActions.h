#pragma once
// The View menu's entries made from the view settings table (model/ViewSettings.h), bound to
// the 3D view: one checkable action per bool setting, and one per colour setting that opens a
// colour dialog (its icon a swatch of the colour). Toggling or choosing is an undoable step
// changing the view's settings; check marks and swatches follow the view's settings however
// they change. GUI thread; the view and the history must outlive this.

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

    // The on/off entries, in the table's order.
    const std::vector<QAction*>& actions() const { return actions_; }
    // The colour entries, in the table's order.
    const std::vector<QAction*>& colourActions() const { return colourActions_; }
    // The action of the setting with that key; nullptr when it has none.
    QAction* action(std::string_view key) const;

private:
    void showSettings(); // the check marks and swatches as the view's settings are
    void chooseColour(const QString& name, glm::vec3 model::ViewSettings::*member);

    views::ParticleView& view_;
    EditHistory& edits_;
    std::vector<QAction*> actions_;
    std::vector<bool model::ViewSettings::*> fields_; // per action
    std::vector<QAction*> colourActions_;
    std::vector<glm::vec3 model::ViewSettings::*> colourFields_; // per colour action
};

} // namespace coalesce::app
