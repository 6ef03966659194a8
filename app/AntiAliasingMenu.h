#pragma once
// View ▸ Anti-Aliasing: multisampling (4×, the default), FXAA or none for the 3D view, on
// screen and in exported images, one entry per mode as model/AntiAliasing.h describes it. One
// checked entry, the view's mode each time the menu opens; choosing one is an undoable step.
// GUI thread; the view and the history must outlive the menu.

#include "views/ParticleView.h"

#include <QMenu>

namespace coalesce::app {

class EditHistory;

class AntiAliasingMenu : public QMenu {
    Q_OBJECT
public:
    AntiAliasingMenu(views::ParticleView& view, EditHistory& edits, QWidget* parent = nullptr);
};

} // namespace coalesce::app
