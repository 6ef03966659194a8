#include "app/AmbientOcclusionDialog.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QSpinBox>

namespace coalesce::app {

using views::render::AmbientOcclusionSettings;
using views::render::OcclusionVolume;

AmbientOcclusionDialog::AmbientOcclusionDialog(const AmbientOcclusionSettings& settings,
                                               QWidget* parent)
    : QDialog(parent), initial_(settings) {
    setObjectName("ambientOcclusionDialog");
    setWindowTitle(tr("Ambient Occlusion"));
    resolution_ = new QSpinBox(this);
    resolution_->setObjectName("aoResolution");
    resolution_->setRange(OcclusionVolume::kMinResolution, OcclusionVolume::kMaxResolution);
    resolution_->setValue(settings.resolution);
    resolution_->setSuffix(tr(" cells"));
    resolution_->setToolTip(tr("Density cells along the data's longest axis: more show finer "
                               "cavities, fewer give smoother shading"));
    strength_ = new QDoubleSpinBox(this);
    strength_->setObjectName("aoStrength");
    strength_->setRange(0.0, AmbientOcclusionSettings::kMaxStrength);
    strength_->setSingleStep(0.1);
    strength_->setValue(settings.strength);
    strength_->setToolTip(tr("How strongly dense surroundings darken"));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* form = new QFormLayout(this);
    form->addRow(tr("Resolution:"), resolution_);
    form->addRow(tr("Strength:"), strength_);
    form->addRow(buttons);
}

AmbientOcclusionSettings AmbientOcclusionDialog::settings() const {
    AmbientOcclusionSettings edited = initial_;
    edited.resolution = resolution_->value();
    edited.strength = strength_->value();
    return edited;
}

} // namespace coalesce::app
