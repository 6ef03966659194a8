#pragma once
// View ▸ Anti-Aliasing: multisampling (4×, the default), FXAA or none for the 3D view, on
// screen and in exported images. One checked entry, the view's mode each time the menu
// opens. GUI thread; the view must outlive the menu.

#include "views/ParticleView.h"

#include <QMenu>

namespace coalesce::app {

class AntiAliasingMenu : public QMenu {
    Q_OBJECT
public:
    explicit AntiAliasingMenu(views::ParticleView& view, QWidget* parent = nullptr);
};

} // namespace coalesce::app
