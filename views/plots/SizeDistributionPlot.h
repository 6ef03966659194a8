#pragma once
// The cluster-size distribution at the current frame (ARCHITECTURE.md §7): per run the number of
// clusters of each size, on logarithmic axes (sizes and counts span decades), markers joined by
// lines; a frame beyond a run's frames shows nothing for it. GUI thread only.

#include "views/plots/ObservablesPlot.h"

namespace coalesce::views {

class SizeDistributionPlot : public ObservablesPlot {
    Q_OBJECT

public:
    explicit SizeDistributionPlot(QWidget* parent = nullptr);

    // Columns: run, frame, size, count (the current frame's clusters, vapour excluded).
    PlotTable table() const override;

protected:
    void rebuild() override;
    void frameChanged() override { rebuild(); }
};

} // namespace coalesce::views
