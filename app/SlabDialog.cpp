#include "app/SlabDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>

namespace coalesce::app {

SlabDialog::SlabDialog(const views::ParticleView::Slab& slab, QWidget* parent) : QDialog(parent) {
    setObjectName("slabDialog");
    setWindowTitle(tr("Slab"));
    enabled_ = new QCheckBox(tr("Show only a slab"), this);
    enabled_->setObjectName("slabEnabled");
    enabled_->setChecked(slab.enabled);
    axis_ = new QComboBox(this);
    axis_->setObjectName("slabAxis");
    axis_->addItems({tr("x"), tr("y"), tr("z")});
    axis_->setCurrentIndex(slab.axis);
    const auto percent = [this](const char* name, double value) {
        auto* box = new QDoubleSpinBox(this);
        box->setObjectName(name);
        box->setRange(0.0, 100.0);
        box->setDecimals(1);
        box->setSuffix(QStringLiteral(" %"));
        box->setValue(100.0 * value);
        return box;
    };
    from_ = percent("slabFrom", slab.from);
    to_ = percent("slabTo", slab.to);
    from_->setToolTip(tr("Where the slab starts, as a share of the box (or the particles' "
                         "extent) along the axis"));
    to_->setToolTip(tr("Where it ends"));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* form = new QFormLayout(this);
    form->addRow(enabled_);
    form->addRow(tr("Along:"), axis_);
    form->addRow(tr("From:"), from_);
    form->addRow(tr("To:"), to_);
    form->addRow(buttons);

    const auto changed = [this] { Q_EMIT slabChanged(this->slab()); };
    connect(enabled_, &QCheckBox::toggled, this, changed);
    connect(axis_, &QComboBox::currentIndexChanged, this, changed);
    // The range may not turn over: each end limits the other.
    connect(from_, &QDoubleSpinBox::valueChanged, this, [this, changed](double v) {
        to_->setMinimum(v);
        changed();
    });
    connect(to_, &QDoubleSpinBox::valueChanged, this, [this, changed](double v) {
        from_->setMaximum(v);
        changed();
    });
    to_->setMinimum(from_->value());
    from_->setMaximum(to_->value());
}

views::ParticleView::Slab SlabDialog::slab() const {
    return {enabled_->isChecked(), axis_->currentIndex(), from_->value() / 100.0,
            to_->value() / 100.0};
}

} // namespace coalesce::app
