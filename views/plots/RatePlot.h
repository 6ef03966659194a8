#pragma once
// The nucleation rate J and the critical size n* of each run by both methods (ARCHITECTURE.md
// §6, §7): the threshold method (Yasuoka–Matsumoto J, n* from growth probabilities; filled
// discs) and the mean first passage time (open squares), side by side in two panes, one colour
// per run. Runs that form a parameter sweep (views/plots/RunSweep) stand at their swept value,
// each method's points joined; other runs stand in a row of categories. What a method did not
// find is named in the pane instead of drawn. GUI thread only.

#include "views/plots/ObservablesPlot.h"
#include "views/plots/RunSweep.h"

#include <optional>

class QCPAxisRect;
class QCPItemText;

namespace coalesce::views {

class RatePlot : public ObservablesPlot {
    Q_OBJECT

public:
    enum class Method { Threshold, Mfpt };
    // What one run gives by one method.
    struct Estimate {
        std::optional<double> rate;
        QString rateUnit;
        std::optional<double> criticalSize;
    };
    static Estimate estimateOf(const model::ClusterRun& run, Method method);

    explicit RatePlot(QWidget* parent = nullptr);

    // The sweep the runs form, if they do.
    const std::optional<RunSweep>& sweep() const { return sweep_; }
    // Where run `index` stands on the shared horizontal axis.
    double positionOf(std::size_t index) const;
    QCPAxisRect& ratePane() { return *ratePane_; }
    QCPAxisRect& criticalSizePane() { return *criticalSizePane_; }

    // Columns: run, swept_parameter, swept_value, method (threshold, mfpt), J, J_unit, J_found,
    // n_star, n_star_found; a value not found is empty.
    PlotTable table() const override;

protected:
    void rebuild() override;

private:
    void drawPane(QCPAxisRect& pane, QCPItemText& note, bool rates);
    void labelHorizontalAxes();

    QCPAxisRect* ratePane_;
    QCPAxisRect* criticalSizePane_;
    QCPItemText* rateNote_;
    QCPItemText* criticalSizeNote_;
    std::optional<RunSweep> sweep_;
};

} // namespace coalesce::views
