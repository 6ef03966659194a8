#pragma once
// One plot of the observables panel (ARCHITECTURE.md §7): a QCustomPlot of some runs' nucleation
// observables, one colour per run with their titles in the legend, whose values the user copies
// (Ctrl+C or the context menu: tab-separated) and exports (CSV; the picture as PNG, SVG or PDF).
// Subclasses draw what rebuild() and frameChanged() say and list it in table(). GUI thread only;
// the runs are shared, immutable. Exports write atomically and throw model::Error naming the file.

#include "views/plots/PlotRun.h"
#include "views/plots/PlotTable.h"

#include <QSize>
#include <QString>
#include <QWidget>
#include <cstddef>
#include <vector>

class QCPAxisRect;
class QCPTextElement;
class QCustomPlot;
class QMenu;

namespace coalesce::views {

class ObservablesPlot : public QWidget {
    Q_OBJECT

public:
    // `key` names the plot in model::ComparisonSetup::plots and in file names; `title` is drawn
    // above it.
    ObservablesPlot(QString key, QString title, QWidget* parent);

    const QString& key() const { return key_; }
    const QString& title() const { return title_; }
    QCustomPlot& plot() { return *plot_; }

    // The runs to draw, first to last, and redraws.
    void setRuns(std::vector<PlotRun> runs);
    // The frame the user is at (an index into the runs' frames, as the Workbench's current frame).
    void setCurrentFrame(std::size_t frame);
    std::size_t currentFrame() const { return currentFrame_; }

    // What the plot shows, as its CSV and clipboard table.
    virtual PlotTable table() const = 0;
    void copyToClipboard() const;
    // Throw model::Error naming the file when it cannot be written. exportImage() takes the
    // format from the suffix (.png, .svg, .pdf); an empty size is the widget's (at least 400×300).
    void exportCsv(const QString& path) const;
    void exportImage(const QString& path, QSize size = {}) const;

Q_SIGNALS:
    // A click on a time axis asks for this frame.
    void frameRequested(std::size_t frame);
    void exported(const QString& message);
    void exportFailed(const QString& message);

protected:
    const std::vector<PlotRun>& runs() const { return runs_; }
    // Draw everything for runs() anew.
    virtual void rebuild() = 0;
    // Only the current frame changed.
    virtual void frameChanged() {}
    // Fonts, grid and ticks of the house style on the axes of `rect`.
    static void styleAxes(QCPAxisRect& rect);
    // What the title above the plot says now (title() until changed).
    void setShownTitle(const QString& text);
    // The text of a number in a table: shortest round-trip form.
    static QString number(double value);

private:
    void showContextMenu(const QPoint& at);
    void askForCsvPath();
    void askForImagePath();

    QString key_;
    QString title_;
    QCustomPlot* plot_;
    QCPTextElement* shownTitle_;
    std::vector<PlotRun> runs_;
    std::size_t currentFrame_ = 0;
};

} // namespace coalesce::views
