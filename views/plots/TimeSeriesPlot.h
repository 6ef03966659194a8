#pragma once
// An observable of every frame against time (ARCHITECTURE.md §7): the clusters of at least
// n_threshold molecules, or the largest cluster, one line per run, with the time cursor at the
// current frame. A click (no drag) on the plot asks for the frame nearest in time of the first
// run; dragging pans and the wheel zooms the time axis. GUI thread only.

#include "views/plots/ObservablesPlot.h"

class QCPItemStraightLine;

namespace coalesce::views {

class TimeSeriesPlot : public ObservablesPlot {
    Q_OBJECT

public:
    enum class Quantity { ClustersAtThreshold, LargestCluster };

    TimeSeriesPlot(Quantity quantity, QWidget* parent = nullptr);

    // Columns: run, frame, timestep, time, then clusters_at_threshold or largest_cluster.
    PlotTable table() const override;
    // Where the cursor is drawn, in the time axis' unit; nullopt while the current frame is
    // beyond the first run's frames (or there is no run).
    std::optional<double> cursorTime() const;

protected:
    void rebuild() override;
    void frameChanged() override;

private:
    double valueAt(const model::FrameObservables& frame) const;
    QString valueAxisLabel() const;
    void placeCursor();
    void requestFrameAt(double pixelX);

    Quantity quantity_;
    QCPItemStraightLine* cursor_;
    QPoint pressedAt_;
};

} // namespace coalesce::views
