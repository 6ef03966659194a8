#include "app/AmbientOcclusionDialog.h"

#include "model/ViewSettings.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QSpinBox>

namespace coalesce::app {

using views::render::AmbientOcclusionSettings;

namespace {

// A field's range, tip and row label from its view setting's declaration.
template <class SpinBox> QString declared(SpinBox& box, const char* key, double value) {
    const model::ViewSettingDescriptor& d = *model::viewSettingDescriptor(key);
    box.setRange(d.minimum, d.maximum);
    box.setValue(value);
    box.setToolTip(QString::fromUtf8(d.tip));
    return QString::fromUtf8(d.label) + QLatin1Char(':');
}

} // namespace

AmbientOcclusionDialog::AmbientOcclusionDialog(const AmbientOcclusionSettings& settings,
                                               QWidget* parent)
    : QDialog(parent), initial_(settings) {
    setObjectName("ambientOcclusionDialog");
    setWindowTitle(tr("Ambient Occlusion"));
    resolution_ = new QSpinBox(this);
    resolution_->setObjectName("aoResolution");
    resolution_->setSuffix(tr(" cells"));
    const QString resolutionLabel =
        declared(*resolution_, "occlusionResolution", settings.resolution);
    strength_ = new QDoubleSpinBox(this);
    strength_->setObjectName("aoStrength");
    strength_->setSingleStep(0.1);
    const QString strengthLabel = declared(*strength_, "occlusionStrength", settings.strength);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* form = new QFormLayout(this);
    form->addRow(resolutionLabel, resolution_);
    form->addRow(strengthLabel, strength_);
    form->addRow(buttons);
}

AmbientOcclusionSettings AmbientOcclusionDialog::settings() const {
    AmbientOcclusionSettings edited = initial_;
    edited.resolution = resolution_->value();
    edited.strength = strength_->value();
    return edited;
}

} // namespace coalesce::app
