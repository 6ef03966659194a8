#pragma once
// View ▸ Slab…: a non-modal dialog that narrows the 3D view to a slab along x, y or z, to
// look inside a dense block; every edit applies at once (slabChanged).

#include "views/ParticleView.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;

namespace coalesce::app {

class SlabDialog : public QDialog {
    Q_OBJECT
public:
    explicit SlabDialog(const views::ParticleView::Slab& slab, QWidget* parent = nullptr);
    views::ParticleView::Slab slab() const;

Q_SIGNALS:
    void slabChanged(const coalesce::views::ParticleView::Slab& slab);

private:
    QCheckBox* enabled_ = nullptr;
    QComboBox* axis_ = nullptr;
    QDoubleSpinBox* from_ = nullptr; // percent of the extent
    QDoubleSpinBox* to_ = nullptr;
};

} // namespace coalesce::app
