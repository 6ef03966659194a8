#pragma once
// View ▸ Ambient Occlusion Settings…: the density volume's resolution and the darkening
// strength, each field's range, tip and label from its view setting's declaration
// (model/ViewSettings.h), as the menu, sessions and `coalesce render` have them.

#include "views/render/OcclusionVolume.h"

#include <QDialog>

class QDoubleSpinBox;
class QSpinBox;

namespace coalesce::app {

class AmbientOcclusionDialog : public QDialog {
    Q_OBJECT
public:
    AmbientOcclusionDialog(const views::render::AmbientOcclusionSettings& settings,
                           QWidget* parent = nullptr);
    // What the fields say, enabled as given.
    views::render::AmbientOcclusionSettings settings() const;

private:
    views::render::AmbientOcclusionSettings initial_;
    QSpinBox* resolution_ = nullptr;
    QDoubleSpinBox* strength_ = nullptr;
};

} // namespace coalesce::app
