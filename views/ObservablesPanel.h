#pragma once
// The "Observables" dock (ARCHITECTURE.md §7): plots of the nucleation observables — clusters of
// at least n_threshold molecules and the largest cluster over time, the size distribution at the
// current frame, J and n* by both methods — for the runs the current data set's comparison
// set-up compares (two or more), else for the active run; one colour per run (views/RunPalette),
// the time cursor at the Workbench's current frame. Which plots are shown is the set-up's
// `plots`, by the keys plotKeys() lists (none named: all shown); the toggles ask for a change
// through plotsRequested() and a time plot's click through frameRequested(): the window makes
// the undo step and sets the frame. GUI thread only; the Workbench must outlive the panel.

#include "model/Workbench.h"
#include "views/plots/PlotRun.h"

#include <QWidget>
#include <string>
#include <vector>

class QGridLayout;
class QLabel;
class QToolButton;

namespace coalesce::views {

class ObservablesPlot;

class ObservablesPanel : public QWidget {
    Q_OBJECT

public:
    explicit ObservablesPanel(model::Workbench& workbench, QWidget* parent = nullptr);

    // Every plot's key, in the order they are laid out: "clusters_over_time",
    // "largest_cluster", "size_distribution", "rate_and_critical_size".
    static const std::vector<std::string>& plotKeys();
    // The plots a set-up shows: its `plots` that are keys, in plotKeys() order; all for none.
    static std::vector<std::string> shownPlots(const model::ComparisonSetup& setup);

    // nullptr for a key that is none of plotKeys().
    ObservablesPlot* plot(const std::string& key) const;
    QToolButton* toggle(const std::string& key) const;
    // What the plots draw now, first to last.
    const std::vector<PlotRun>& runs() const { return runs_; }

Q_SIGNALS:
    // The user wants data set `dataSet` to show these plots (plotKeys() order).
    void plotsRequested(coalesce::model::DataSetId dataSet, const std::vector<std::string>& plots);
    void frameRequested(std::size_t frame);
    void exported(const QString& message);
    void exportFailed(const QString& message);

private:
    struct Entry {
        std::string key;
        ObservablesPlot* plot;
        QToolButton* toggle;
    };

    void addPlot(ObservablesPlot* plot, const QString& toggleText);
    void requestToggle(const std::string& key, bool shown);
    // The Workbench's runs and shown plots into the plots, toggles and caption.
    void sync();
    void syncFrame();
    std::vector<PlotRun> runsToShow() const;

    model::Workbench& workbench_;
    std::vector<Entry> entries_;
    std::vector<PlotRun> runs_;
    QGridLayout* grid_;
    QLabel* caption_;
};

} // namespace coalesce::views
