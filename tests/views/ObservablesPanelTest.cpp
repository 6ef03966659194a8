// The observables panel on screen (xvfb-run): with two runs compared, each plot draws one series
// per run with that run's values in its colour (the graphs' data and the grabbed pixels), the
// time cursor follows the Workbench's current frame and a click on a time plot asks for a frame,
// the size distribution is the current frame's, J and n* stand at the swept parameter when the
// runs form a sweep and in categories otherwise, with what a method did not find named; values
// copy to the clipboard and export as CSV, the plots as PNG, SVG and PDF; the toggles ask for the
// set-up's plots and show what it holds. Set COALESCE_SCREENSHOT_DIR to keep the panel's image.

#include "views/ObservablesPanel.h"

#include "model/data/Error.h"
#include "model/io/FrameCache.h"
#include "tests/support/ObservablesRuns.h"
#include "views/RunPalette.h"
#include "views/plots/QCustomPlotHeader.h"
#include "views/plots/RatePlot.h"
#include "views/plots/SizeDistributionPlot.h"
#include "views/plots/TimeSeriesPlot.h"

#include <QApplication>
#include <QClipboard>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <memory>

using namespace coalesce;
using views::ObservablesPanel;
using views::ObservablesPlot;

namespace {

constexpr std::size_t kFrames = 50;

// Run A: N(≥ n) = i / 5, largest 2i, sizes {1: 100 − i, i + 2: 1}; J and n* by the threshold
// method, MFPT not found. Run B: N(≥ n) = i / 10, largest i, sizes {2: 50, i + 3: 2}; J by the
// threshold method without n*, and both by MFPT.
std::shared_ptr<const model::ClusterRun> runOf(bool first, const std::string& kind,
                                               const std::string& parameters,
                                               const std::string& name = {}) {
    std::vector<model::FrameObservables> frames(kFrames);
    for (std::uint32_t i = 0; i < kFrames; ++i) {
        model::FrameObservables& f = frames[i];
        f.timestep = 100 * i;
        f.time = 100.0 * i;
        f.clustersAtThreshold = first ? i / 5 : i / 10;
        f.largestCluster = first ? 2 * i : i;
        f.sizeDistribution =
            first ? std::vector<std::pair<std::uint32_t, std::uint32_t>>{{1, 100 - i}, {i + 2, 1}}
                  : std::vector<std::pair<std::uint32_t, std::uint32_t>>{{2, 50}, {i + 3, 2}};
    }
    model::NucleationRate rate;
    rate.found = true;
    rate.rate = first ? 2e-3 : 5e-4;
    rate.unit = "clusters / (length^3 · timestep)";
    model::CriticalSize critical;
    critical.found = first;
    critical.size = first ? 12.5 : 0.0;
    model::MfptRate mfpt;
    if (!first) {
        mfpt.found = true;
        mfpt.rate = 7e-4;
        mfpt.criticalSize = 15.0;
        mfpt.unit = rate.unit;
    }
    model::ClusterRunInfo info;
    info.name = !name.empty() ? name : first ? "a" : "b";
    info.kind = kind;
    info.parameters = parameters;
    info.title = first ? "run A" : "run B";
    return tests::observablesRun(std::move(info),
                                 model::Observables(10, std::move(frames), rate, critical, mfpt));
}

// Pixels within `tolerance` of `colour` in each channel.
int pixelsNear(const QImage& image, const QColor& colour, int tolerance = 12) {
    int count = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QRgb p = image.pixel(x, y);
            count += std::abs(qRed(p) - colour.red()) <= tolerance &&
                     std::abs(qGreen(p) - colour.green()) <= tolerance &&
                     std::abs(qBlue(p) - colour.blue()) <= tolerance;
        }
    return count;
}

QByteArray fileBytes(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

} // namespace

class ObservablesPanelTest : public QObject {
    Q_OBJECT

private:
    std::unique_ptr<model::Workbench> workbench_;
    std::unique_ptr<ObservablesPanel> panel_;
    model::DataSetId dataSet_ = model::kNoDataSet;
    model::ClusterRunId a_ = model::kNoClusterRun;
    model::ClusterRunId b_ = model::kNoClusterRun;

    ObservablesPlot& plot(const char* key) { return *panel_->plot(key); }
    QCustomPlot& custom(const char* key) { return plot(key).plot(); }
    views::TimeSeriesPlot& timePlot(const char* key) {
        return static_cast<views::TimeSeriesPlot&>(plot(key));
    }
    views::RatePlot& ratePlot() {
        return static_cast<views::RatePlot&>(plot("rate_and_critical_size"));
    }
    // Compares runs a_ and b_ with these plots shown.
    void compare(std::vector<std::string> plots = {}) {
        model::ComparisonSetup setup = workbench_->comparison(dataSet_);
        setup.runs = {a_, b_};
        setup.plots = std::move(plots);
        workbench_->setComparison(dataSet_, setup);
    }
    QImage grabbed(const char* key) {
        custom(key).replot();
        return custom(key).grab().toImage();
    }

private Q_SLOTS:
    void init() {
        workbench_ = std::make_unique<model::Workbench>();
        dataSet_ = tests::addTwoParticleDataSet(*workbench_, kFrames);
        a_ = workbench_->addClusterRun(
            dataSet_, runOf(true, "geometric", "cutoff=1.5,min_size=2,neighbours=4"));
        b_ = workbench_->addClusterRun(
            dataSet_, runOf(false, "geometric", "cutoff=1.7,min_size=2,neighbours=4"));
        workbench_->setActiveClusterRun(a_);
        panel_ = std::make_unique<ObservablesPanel>(*workbench_);
        // As the window wires it (app/MainWindowObservables.cpp), without the undo step.
        connect(panel_.get(), &ObservablesPanel::frameRequested, workbench_.get(),
                &model::Workbench::setCurrentFrameIndex);
        panel_->resize(1200, 760);
        panel_->show();
        QVERIFY(QTest::qWaitForWindowExposed(panel_.get()));
        compare();
    }
    void cleanup() {
        QTest::qWait(50); // the plots' queued replots
        if (const QByteArray dir = qgetenv("COALESCE_SCREENSHOT_DIR"); !dir.isEmpty())
            panel_->grab().save(
                QDir(QString::fromLocal8Bit(dir))
                    .filePath(
                        QStringLiteral("observables-%1.png").arg(QTest::currentTestFunction())));
        panel_.reset();
        workbench_.reset();
    }

    void anActiveRunAloneIsPlottedUntilTwoRunsAreCompared() {
        workbench_->setComparison(dataSet_, {});
        QCOMPARE(panel_->runs().size(), std::size_t(1));
        QCOMPARE(panel_->runs().front().id, a_);
        QCOMPARE(custom("largest_cluster").graphCount(), 1);
        compare();
        QCOMPARE(panel_->runs().size(), std::size_t(2));
        QCOMPARE(custom("largest_cluster").graphCount(), 2);
    }

    void eachTimePlotDrawsOneSeriesPerRunWithItsValues() {
        for (const char* key : {"clusters_over_time", "largest_cluster"}) {
            QCustomPlot& p = custom(key);
            QCOMPARE(p.graphCount(), 2);
            for (int run = 0; run < 2; ++run) {
                const QCPGraph* graph = p.graph(run);
                QCOMPARE(graph->pen().color(), views::runColour(std::size_t(run)));
                QCOMPARE(graph->name(),
                         run == 0 ? QStringLiteral("run A") : QStringLiteral("run B"));
                QCOMPARE(graph->data()->size(), int(kFrames));
                const auto at30 = graph->data()->at(30);
                QCOMPARE(at30->key, 3000.0);
                const bool clusters = std::string_view(key) == "clusters_over_time";
                QCOMPARE(at30->value, clusters ? (run == 0 ? 6.0 : 3.0) : (run == 0 ? 60.0 : 30.0));
            }
            QCOMPARE(p.xAxis->label(), QStringLiteral("time (timesteps)"));
        }
        QCOMPARE(custom("clusters_over_time").yAxis->label(),
                 QStringLiteral("clusters with ≥ 10 molecules"));
    }

    void theRunsColoursAreDrawnInEveryPlot() {
        for (const char* key : {"clusters_over_time", "largest_cluster", "size_distribution",
                                "rate_and_critical_size"}) {
            const QImage image = grabbed(key);
            QVERIFY2(pixelsNear(image, views::runColour(0)) > 20, key);
            QVERIFY2(pixelsNear(image, views::runColour(1)) > 20, key);
        }
    }

    void theSizeDistributionIsTheCurrentFrames() {
        QCustomPlot& p = custom("size_distribution");
        QCOMPARE(p.graphCount(), 2);
        QCOMPARE(p.xAxis->scaleType(), QCPAxis::stLogarithmic);
        QCOMPARE(p.yAxis->scaleType(), QCPAxis::stLogarithmic);
        workbench_->setCurrentFrameIndex(20);
        const QCPGraph* a = p.graph(0);
        QCOMPARE(a->data()->size(), 2);
        QCOMPARE(a->data()->at(0)->key, 1.0);
        QCOMPARE(a->data()->at(0)->value, 80.0);
        QCOMPARE(a->data()->at(1)->key, 22.0);
        QCOMPARE(p.graph(1)->data()->at(1)->key, 23.0);
        QCOMPARE(p.graph(1)->data()->at(1)->value, 2.0);
    }

    void theCursorFollowsTheCurrentFrame() {
        views::TimeSeriesPlot& t = timePlot("largest_cluster");
        QCOMPARE(t.cursorTime(), std::optional<double>(0.0));
        workbench_->setCurrentFrameIndex(25);
        QCOMPARE(t.cursorTime(), std::optional<double>(2500.0));
        QCOMPARE(timePlot("clusters_over_time").cursorTime(), std::optional<double>(2500.0));
        // The cursor's near-black is drawn at that time and not at the old one, by repainting its
        // own layer (no full replot).
        QCustomPlot& p = custom("largest_cluster");
        QCOMPARE(p.layer("overlay")->mode(), QCPLayer::lmBuffered);
        const QImage image = p.grab().toImage();
        const int x = int(std::lround(p.xAxis->coordToPixel(2500.0)));
        const int y = p.axisRect()->rect().center().y();
        const QColor cursor(40, 40, 40);
        int cursorPixels = 0;
        int elsewhere = 0;
        for (int dy = -40; dy <= 40; ++dy) {
            for (int dx = -1; dx <= 1; ++dx)
                cursorPixels += pixelsNear(image.copy(x + dx, y + dy, 1, 1), cursor, 30);
            elsewhere += pixelsNear(image.copy(int(p.xAxis->coordToPixel(0.0)) + 2, y + dy, 1, 1),
                                    cursor, 30);
        }
        QVERIFY(cursorPixels >= 60);
        QCOMPARE(elsewhere, 0);
    }

    void clickingATimePlotSetsTheFrame() {
        QCustomPlot& p = custom("clusters_over_time");
        const QPoint at(int(std::lround(p.xAxis->coordToPixel(3100.0))),
                        p.axisRect()->rect().center().y());
        QTest::mouseClick(&p, Qt::LeftButton, Qt::NoModifier, at);
        QCOMPARE(workbench_->currentFrameIndex(), std::size_t(31));
        QCOMPARE(timePlot("clusters_over_time").cursorTime(), std::optional<double>(3100.0));
    }

    void sweptRunsStandAtTheSweptValue() {
        views::RatePlot& r = ratePlot();
        // The legend names the runs, then the methods.
        QCOMPARE(r.plot().legend->itemCount(), 4);
        QCOMPARE(r.plot()
                     .legend->itemWithPlottable(r.plot().graph(r.plot().graphCount() - 4))
                     ->plottable()
                     ->name(),
                 QStringLiteral("run A"));
        QVERIFY(r.sweep().has_value());
        QCOMPARE(r.sweep()->key, std::string("cutoff"));
        QCOMPARE(panel_->findChild<QLabel*>("observablesCaption")->text(),
                 QStringLiteral("Comparing 2 runs, a sweep over cutoff"));
        QCOMPARE(r.positionOf(0), 1.5);
        QCOMPARE(r.positionOf(1), 1.7);
        QVERIFY(r.ratePane().axis(QCPAxis::atBottom)->label().startsWith("cutoff"));
        QCOMPARE(r.ratePane().axis(QCPAxis::atLeft)->scaleType(), QCPAxis::stLogarithmic);
        // The found points: J of a and b (threshold), J of b (MFPT); n* of a (threshold) and of
        // b (MFPT); each where its run stands, with its value.
        std::vector<std::tuple<QCPAxisRect*, double, double>> points;
        QCustomPlot& p = r.plot();
        for (int i = 0; i < p.graphCount(); ++i) {
            const QCPGraph* g = p.graph(i);
            if (g->data()->size() == 1 && g->lineStyle() == QCPGraph::lsNone)
                points.emplace_back(g->keyAxis()->axisRect(), g->data()->at(0)->key,
                                    g->data()->at(0)->value);
        }
        const auto has = [&](QCPAxisRect* pane, double key, double value) {
            return std::find(points.begin(), points.end(), std::make_tuple(pane, key, value)) !=
                   points.end();
        };
        QCOMPARE(points.size(), std::size_t(5));
        QVERIFY(has(&r.ratePane(), 1.5, 2e-3));
        QVERIFY(has(&r.ratePane(), 1.7, 5e-4));
        QVERIFY(has(&r.ratePane(), 1.7, 7e-4));
        QVERIFY(has(&r.criticalSizePane(), 1.5, 12.5));
        QVERIFY(has(&r.criticalSizePane(), 1.7, 15.0));
    }

    void runsOfDifferentKindsStandAsCategoriesAndMissingEstimatesAreNamed() {
        const model::ClusterRunId c = workbench_->addClusterRun(
            dataSet_, runOf(false, "distance", "cutoff=1.5,min_size=2", "c"));
        model::ComparisonSetup setup = workbench_->comparison(dataSet_);
        setup.runs = {a_, c};
        workbench_->setComparison(dataSet_, setup);
        views::RatePlot& r = ratePlot();
        QVERIFY(!r.sweep().has_value());
        QCOMPARE(r.positionOf(0), 1.0);
        QCOMPARE(r.positionOf(1), 2.0);
        QCOMPARE(r.ratePane().axis(QCPAxis::atBottom)->label(), QStringLiteral("run"));
        QString notes;
        for (int i = 0; i < r.plot().itemCount(); ++i)
            if (auto* text = qobject_cast<QCPItemText*>(r.plot().item(i)))
                notes += text->text() + QLatin1Char('\n');
        QVERIFY2(notes.contains(QStringLiteral("MFPT not found: a")), qPrintable(notes));
        QVERIFY2(notes.contains(QStringLiteral("threshold method not found: c")),
                 qPrintable(notes));
    }

    void copyPutsThePlotsValuesOnTheClipboard() {
        workbench_->setCurrentFrameIndex(3);
        plot("size_distribution").copyToClipboard();
        QCOMPARE(QApplication::clipboard()->text(), QStringLiteral("run\tframe\tsize\tcount\n"
                                                                   "a\t3\t1\t97\na\t3\t5\t1\n"
                                                                   "b\t3\t2\t50\nb\t3\t6\t2\n"));
        // Ctrl+C on the plot does the same.
        QApplication::clipboard()->clear();
        panel_->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(panel_.get()));
        custom("size_distribution").setFocus();
        QTRY_VERIFY(custom("size_distribution").hasFocus());
        QTest::keyClick(&custom("size_distribution"), Qt::Key_C, Qt::ControlModifier);
        QVERIFY(QApplication::clipboard()->text().startsWith(QStringLiteral("run\tframe\tsize")));
    }

    void csvExportWritesTheValues() {
        QTemporaryDir dir;
        const QString largest = dir.filePath("largest.csv");
        plot("largest_cluster").exportCsv(largest);
        const QList<QByteArray> lines = fileBytes(largest).split('\n');
        QCOMPARE(lines.size(), int(2 * kFrames + 2)); // header, rows, the last line's end
        QCOMPARE(lines[0], QByteArray("run,frame,timestep,time,largest_cluster"));
        QCOMPARE(lines[8], QByteArray("a,7,700,700,14"));
        QCOMPARE(lines[kFrames + 8], QByteArray("b,7,700,700,7"));
        const QString rates = dir.filePath("rates.csv");
        plot("rate_and_critical_size").exportCsv(rates);
        QCOMPARE(fileBytes(rates),
                 QByteArray("run,swept_parameter,swept_value,method,J,J_unit,J_found,n_star,"
                            "n_star_found\n"
                            "a,cutoff,1.5,threshold,0.002,clusters / (length^3 · timestep),true,"
                            "12.5,true\n"
                            "a,cutoff,1.5,mfpt,,,false,,false\n"
                            "b,cutoff,1.7,threshold,5e-04,clusters / (length^3 · timestep),true,,"
                            "false\n"
                            "b,cutoff,1.7,mfpt,7e-04,clusters / (length^3 · timestep),true,15,"
                            "true\n"));
    }

    void plotsExportAsPngSvgAndPdf() {
        QTemporaryDir dir;
        ObservablesPlot& p = plot("clusters_over_time");
        p.exportImage(dir.filePath("n.png"), QSize(800, 500));
        const QImage png(dir.filePath("n.png"));
        QCOMPARE(png.size(), QSize(1600, 1000)); // twice the pixels, for print
        QVERIFY(pixelsNear(png, views::runColour(0)) > 50);
        p.exportImage(dir.filePath("n.svg"), QSize(800, 500));
        const QByteArray svg = fileBytes(dir.filePath("n.svg"));
        QVERIFY(svg.contains("<svg") && svg.contains("</svg>"));
        QVERIFY(svg.contains(views::runColour(1).name().toLatin1()));
        p.exportImage(dir.filePath("n.pdf"), QSize(800, 500));
        const QByteArray pdf = fileBytes(dir.filePath("n.pdf"));
        QVERIFY(pdf.startsWith("%PDF-"));
        QVERIFY(pdf.trimmed().endsWith("%%EOF"));
        QVERIFY_THROWS_EXCEPTION(model::Error, p.exportImage(dir.filePath("n.gif")));
        QVERIFY(!QFile::exists(dir.filePath("n.gif")));
        QVERIFY_THROWS_EXCEPTION(model::Error, p.exportCsv(dir.filePath("missing/n.csv")));
    }

    void togglesAskForTheSetUpsPlotsAndShowWhatItHolds() {
        QSignalSpy requested(panel_.get(), &ObservablesPanel::plotsRequested);
        QToolButton* sizes = panel_->toggle("size_distribution");
        QVERIFY(sizes->isChecked());
        QVERIFY(plot("size_distribution").isVisible());
        QTest::mouseClick(sizes, Qt::LeftButton);
        QCOMPARE(requested.size(), 1);
        QCOMPARE(requested[0][0].value<model::DataSetId>(), dataSet_);
        const std::vector<std::string> asked = requested[0][1].value<std::vector<std::string>>();
        QCOMPARE(asked, (std::vector<std::string>{"clusters_over_time", "largest_cluster",
                                                  "rate_and_critical_size"}));
        // Nothing changes until the set-up does (the window's undo step).
        QVERIFY(sizes->isChecked());
        compare(asked);
        QVERIFY(!sizes->isChecked());
        QVERIFY(!plot("size_distribution").isVisible());
        QVERIFY(plot("rate_and_critical_size").isVisible());
        // The last plot shown cannot be hidden.
        compare({"largest_cluster"});
        QVERIFY(!panel_->toggle("largest_cluster")->isEnabled());
        QVERIFY(panel_->toggle("size_distribution")->isEnabled());
        QVERIFY(plot("largest_cluster").isVisible());
        QVERIFY(!plot("clusters_over_time").isVisible());
    }
};

int main(int argc, char** argv) {
    QApplication application(argc, argv);
    ObservablesPanelTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "ObservablesPanelTest.moc"
