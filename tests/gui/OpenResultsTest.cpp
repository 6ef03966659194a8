// Opens saved cluster-run results (*.coalesce-run) in the real main window headless (xvfb-run):
// the geometric run of the demo trajectory, computed here and written with the stamp
// `coalesce analyze` gives it, opens its trajectory first when that is closed (command line),
// comes in renamed when opened again (File ▸ Open Analysis Results), is never shown for a
// changed or missing trajectory but offered for recomputation, which gives the saved labels
// (drag & drop); corrupt, newer and foreign files are refused naming the file; File ▸ Save
// Analysis Results writes the active run so that it reads back the same.
// Set COALESCE_SCREENSHOT_DIR to keep an image of the recompute question (open-results-*.png).

#include "algorithms/ClusterAnalysis.h"
#include "algorithms/ClusterRunRequest.h"
#include "app/MainWindow.h"
#include "model/Workbench.h"
#include "model/io/ClusterRunFile.h"
#include "model/io/TrajectoryOpener.h"
#include "tests/support/MainWindowHarness.h"

#include <QAbstractItemModel>
#include <QAction>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QMessageBox>
#include <QPushButton>
#include <QTableView>
#include <QTest>
#include <memory>

using namespace coalesce;
using views::LogPanel;

namespace {

constexpr int kJobTimeoutMs = 180000; // indexing, inflating, or clustering 101 frames
constexpr std::size_t kCheckedFrame = 50;

std::string native(const QString& path) {
    return QFile::encodeName(path).toStdString();
}

// Same particles in the same clusters, frame by frame.
bool sameLabels(const model::ClusterRun& a, const model::ClusterRun& b) {
    if (a.frameCount() != b.frameCount() || a.timesteps() != b.timesteps())
        return false;
    for (std::size_t f = 0; f < a.frameCount(); ++f) {
        const auto fa = a.labels().frame(f);
        const auto fb = b.labels().frame(f);
        if (*fa.ids != *fb.ids || fa.labels.labels() != fb.labels.labels())
            return false;
    }
    return true;
}

} // namespace

class OpenResultsTest : public QObject, public tests::MainWindowHarness {
    Q_OBJECT

private:
    std::shared_ptr<const model::ClusterRun> reference_; // geometric d=1.5 on the demo
    std::size_t demoFrames_ = 0;
    QString results_; // reference_ stamped for the demo, as `coalesce analyze` writes it

    model::DataSetId dataSetOf(const QString& path) const {
        for (const model::DataSet* d : workbench_->dataSets())
            if (QFileInfo(QString::fromStdString(d->trajectory().path)).canonicalFilePath() ==
                QFileInfo(path).canonicalFilePath())
                return d->id();
        return model::kNoDataSet;
    }
    std::vector<std::shared_ptr<const model::ClusterRun>> runsOf(model::DataSetId id) const {
        std::vector<std::shared_ptr<const model::ClusterRun>> runs;
        for (const model::ClusterRunId run : workbench_->clusterRuns(id))
            runs.push_back(workbench_->clusterRun(run));
        return runs;
    }
    std::size_t runCount() const {
        std::size_t n = 0;
        for (const model::DataSet* d : workbench_->dataSets())
            n += workbench_->clusterRuns(d->id()).size();
        return n;
    }
    // The demo copied to `folder` with results for the copy beside it; returns the copy.
    QString copyDemoWithResults(const QString& folder, const QString& resultsPath) {
        QDir().mkpath(temp_.filePath(folder));
        const QString copy = temp_.filePath(folder + "/traj.dump.gz");
        if (!QFile::copy(kDemo, copy))
            return {};
        model::io::writeClusterRunFile(*reference_, model::io::stampOf(native(copy), demoFrames_),
                                       native(resultsPath));
        return copy;
    }
    QMessageBox* staleDialog() {
        QMessageBox* dialog = nullptr;
        if (!QTest::qWaitFor(
                [&] {
                    dialog = window_->findChild<QMessageBox*>("staleResultsDialog");
                    return dialog != nullptr && dialog->isVisible();
                },
                kJobTimeoutMs))
            return nullptr;
        return dialog;
    }

private Q_SLOTS:
    void initTestCase() {
        QVERIFY(startWorkbench("coalesce-open-results-test"));

        // What `coalesce analyze traj.dump.gz --criterion geometric:cutoff=1.5 --out DIR` keeps:
        // the stamp is of the .gz as named, not of its inflated copy.
        model::io::OpenOptions options;
        options.cacheDirectory = native(temp_.filePath("cache"));
        model::ProgressToken progress;
        const model::Trajectory demo = model::io::openTrajectory(native(kDemo), progress, options);
        demoFrames_ = demo.frameCount();
        QCOMPARE(demoFrames_, 101u);
        reference_ = algorithms::ClusterAnalysis::run(
            demo, demo.types,
            {algorithms::ClusterRunRequest::parse("geometric:cutoff=1.5,name=geometric")}, {},
            progress)[0];
        QVERIFY(reference_->labels().clusterCount(kCheckedFrame) > 0);
        results_ = temp_.filePath("demo.coalesce-run");
        model::io::writeClusterRunFile(*reference_, model::io::stampOf(native(kDemo), demoFrames_),
                                       native(results_));

        QVERIFY(showNewWindow());
    }

    void cleanupTestCase() {
        window_.reset();
        workbench_.reset();
    }

    void saveIsDisabledWithoutAnActiveRun() {
        QVERIFY(!child<QAction>("saveResultsAction")->isEnabled());
        QVERIFY(child<QAction>("openResultsAction")->isEnabled());
    }

    void resultsNamedOnTheCommandLineOpenTheirTrajectoryAndShowTheRun() {
        window_->openFiles({results_}); // what `coalesce FILE.coalesce-run` does
        QTRY_VERIFY_WITH_TIMEOUT(window_->jobs().isIdle(), kJobTimeoutMs);
        QVERIFY2(logged(LogPanel::Severity::Error, {}).isEmpty(),
                 qPrintable(logged(LogPanel::Severity::Error, {}).join('\n')));
        QCOMPARE(workbench_->dataSets().size(), 1u);
        const model::DataSetId demo = dataSetOf(kDemo);
        QVERIFY(demo != model::kNoDataSet);
        const auto runs = runsOf(demo);
        QCOMPARE(runs.size(), 1u);
        QCOMPARE(workbench_->activeClusterRun(), workbench_->clusterRuns(demo)[0]);
        QCOMPARE(runs[0]->info().name, std::string("geometric"));
        QCOMPARE(runs[0]->info().title, reference_->info().title);
        QVERIFY(sameLabels(*runs[0], *reference_));
        QCOMPARE(logged(LogPanel::Severity::Info, "Opened results " + results_).size(), 1);
        QVERIFY(child<QAction>("saveResultsAction")->isEnabled());

        // The cluster table shows the run's clusters at frame 50.
        const std::int64_t timestep = reference_->timesteps()[kCheckedFrame];
        workbench_->setCurrentFrameIndex(kCheckedFrame);
        QTRY_VERIFY_WITH_TIMEOUT(workbench_->shownFrame() &&
                                     workbench_->shownFrame()->timestep == timestep,
                                 kJobTimeoutMs);
        QTRY_COMPARE(std::size_t(child<QTableView>("clusterTable")->model()->rowCount()),
                     reference_->labels().clusterCount(kCheckedFrame));
    }

    void openingTheSameResultsAgainAddsThemUnderAFreeName() {
        child<QAction>("openResultsAction")->trigger();
        QFileDialog* dialog = nullptr;
        QTRY_VERIFY((dialog = window_->findChild<QFileDialog*>("openResultsDialog")) &&
                    dialog->isVisible());
        dialog->selectFile(results_);
        static_cast<QDialog*>(dialog)->accept(); // QFileDialog's own accept() is protected
        QTRY_VERIFY_WITH_TIMEOUT(window_->jobs().isIdle(), kJobTimeoutMs);
        QVERIFY(logged(LogPanel::Severity::Error, {}).isEmpty());
        QCOMPARE(workbench_->dataSets().size(), 1u);
        const model::DataSetId demo = dataSetOf(kDemo);
        const auto runs = runsOf(demo);
        QCOMPARE(runs.size(), 2u);
        QCOMPARE(runs[1]->info().name, std::string("geometric-2"));
        QCOMPARE(runs[1]->info().parameters, reference_->info().parameters);
        QVERIFY(sameLabels(*runs[1], *reference_));
        QCOMPARE(workbench_->activeClusterRun(), workbench_->clusterRuns(demo)[1]);
        const QStringList added = logged(LogPanel::Severity::Info, "renamed from 'geometric'");
        QCOMPARE(added.size(), 1);
        QVERIFY2(added[0].contains("geometric-2"), qPrintable(added[0]));
    }

    void resultsOfAChangedTrajectoryAreNotShownButCanBeRecomputed() {
        const QString results = temp_.filePath("changed.coalesce-run");
        const QString copy = copyDemoWithResults("changed", results);
        QVERIFY(!copy.isEmpty());
        {
            QFile touch(copy);
            QVERIFY(touch.open(QIODevice::ReadWrite));
            QVERIFY(touch.setFileTime(QDateTime::currentDateTime().addSecs(60),
                                      QFileDevice::FileModificationTime));
        }
        const model::io::TrajectoryStamp saved =
            model::io::readClusterRunFile(native(results)).stamp;
        const std::string mismatch =
            saved.describeMismatch(model::io::stampOf(native(copy), demoFrames_));
        QVERIFY(!mismatch.empty());
        const std::size_t runsBefore = runCount();

        QVERIFY(tests::dropFiles(*window_, {results}));
        QMessageBox* dialog = staleDialog();
        QVERIFY(dialog != nullptr);
        QVERIFY2(dialog->text().contains(results) &&
                     dialog->text().contains(QString::fromStdString(mismatch)),
                 qPrintable(dialog->text()));
        QVERIFY(dialog->informativeText().contains("Recompute"));
        QCOMPARE(logged(LogPanel::Severity::Warning, QString::fromStdString(mismatch)).size(), 1);
        keepWidgetScreenshot(*dialog, QStringLiteral("open-results-changed.png"));
        // Nothing stale is shown, and the changed file is not opened unasked.
        QCOMPARE(runCount(), runsBefore);
        QCOMPARE(workbench_->dataSets().size(), 1u);

        QPushButton* recompute = nullptr;
        for (QAbstractButton* button : dialog->buttons())
            if (button->text() == "Recompute")
                recompute = qobject_cast<QPushButton*>(button);
        QVERIFY(recompute != nullptr);
        QTest::mouseClick(recompute, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(dataSetOf(copy) != model::kNoDataSet &&
                                     !workbench_->clusterRuns(dataSetOf(copy)).empty() &&
                                     window_->jobs().isIdle(),
                                 kJobTimeoutMs);
        QVERIFY2(logged(LogPanel::Severity::Error, {}).isEmpty(),
                 qPrintable(logged(LogPanel::Severity::Error, {}).join('\n')));
        const auto runs = runsOf(dataSetOf(copy));
        QCOMPARE(runs.size(), 1u);
        QCOMPARE(runs[0]->info().spec(), reference_->info().spec());
        QVERIFY(sameLabels(*runs[0], *reference_));
        QCOMPARE(workbench_->activeClusterRun(), workbench_->clusterRuns(dataSetOf(copy))[0]);
        QCOMPARE(runCount(), runsBefore + 1);
    }

    void resultsOfAMissingTrajectoryAreOfferedOnTheCurrentOneAndCanBeDeclined() {
        const QString results = temp_.filePath("missing.coalesce-run");
        const QString copy = copyDemoWithResults("missing", results);
        QVERIFY(QFile::remove(copy));
        const std::size_t runsBefore = runCount();
        const std::size_t dataSetsBefore = workbench_->dataSets().size();

        window_->openFiles({results});
        QMessageBox* dialog = staleDialog();
        QVERIFY(dialog != nullptr);
        QVERIFY2(dialog->text().contains(copy) &&
                     dialog->text().contains("cannot inspect the trajectory") &&
                     dialog->text().contains("the trajectory open now is"),
                 qPrintable(dialog->text()));
        QVERIFY2(dialog->informativeText().contains(
                     QString::fromStdString(workbench_->currentDataSet()->displayName())),
                 qPrintable(dialog->informativeText()));
        QTest::mouseClick(dialog->button(QMessageBox::Cancel), Qt::LeftButton);
        QTRY_VERIFY(window_->findChild<QMessageBox*>("staleResultsDialog") == nullptr);
        QVERIFY(window_->jobs().isIdle());
        QCOMPARE(runCount(), runsBefore);
        QCOMPARE(workbench_->dataSets().size(), dataSetsBefore);
        QCOMPARE(logged(LogPanel::Severity::Info, "nor recomputed").size(), 1);
    }

    void corruptNewerAndForeignFilesAreRefusedNamingTheFile() {
        QFile source(results_);
        QVERIFY(source.open(QIODevice::ReadOnly));
        const QByteArray bytes = source.readAll();
        const auto write = [this](const QString& name, const QByteArray& content) {
            const QString path = temp_.filePath(name);
            QFile out(path);
            if (!out.open(QIODevice::WriteOnly) || out.write(content) != content.size())
                return QString();
            return path;
        };
        QByteArray damaged = bytes;
        damaged[damaged.size() / 2] = char(damaged[damaged.size() / 2] ^ 0x40);
        QByteArray newer = bytes;
        newer[8] = char(model::io::kClusterRunFileVersion + 1); // the format version
        const QString corrupt = write("corrupt.coalesce-run", damaged);
        const QString future = write("newer.coalesce-run", newer);
        const QString foreign = write("notes.coalesce-run", "ITEM: TIMESTEP\n0\n");
        QVERIFY(!corrupt.isEmpty() && !future.isEmpty() && !foreign.isEmpty());
        const std::size_t runsBefore = runCount();

        window_->openFiles({corrupt, future, foreign});
        QTRY_VERIFY_WITH_TIMEOUT(window_->jobs().isIdle(), kJobTimeoutMs);
        QMessageBox* dialog = nullptr;
        QTRY_VERIFY((dialog = window_->findChild<QMessageBox*>("errorDialog")) &&
                    dialog->isVisible());
        const struct {
            QString path;
            const char* reason;
        } expected[] = {{corrupt, "damaged"},
                        {future, "written by a newer Coalesce"},
                        {foreign, "is not a Coalesce results file"}};
        for (const auto& e : expected) {
            const QStringList errors = logged(LogPanel::Severity::Error, e.path);
            QCOMPARE(errors.size(), 1);
            QVERIFY2(errors[0].contains(e.reason), qPrintable(errors[0]));
            QVERIFY2(dialog->text().contains(errors[0]), qPrintable(dialog->text()));
        }
        QTest::mouseClick(dialog->button(QMessageBox::Ok), Qt::LeftButton);
        QTRY_VERIFY(window_->findChild<QMessageBox*>("errorDialog") == nullptr);
        QCOMPARE(runCount(), runsBefore);
    }

    void savingTheActiveRunWritesAFileThatReadsBackTheSame() {
        const model::DataSetId demo = dataSetOf(kDemo);
        const model::ClusterRunId active = workbench_->clusterRuns(demo)[1]; // geometric-2
        workbench_->setActiveClusterRun(active);
        const qsizetype errorsBefore = logged(LogPanel::Severity::Error, {}).size();
        QVERIFY(child<QAction>("saveResultsAction")->isEnabled());
        child<QAction>("saveResultsAction")->trigger();
        QFileDialog* dialog = nullptr;
        QTRY_VERIFY((dialog = window_->findChild<QFileDialog*>("saveResultsDialog")) &&
                    dialog->isVisible());
        dialog->selectFile(temp_.filePath("kept")); // the suffix is added
        static_cast<QDialog*>(dialog)->accept();
        QTRY_VERIFY_WITH_TIMEOUT(window_->jobs().isIdle(), kJobTimeoutMs);
        QCOMPARE(logged(LogPanel::Severity::Error, {}).size(), errorsBefore);
        const QString kept = temp_.filePath("kept.coalesce-run");
        QVERIFY(QFile::exists(kept));
        QCOMPARE(logged(LogPanel::Severity::Info, "Saved").size(), 1);

        const model::io::ClusterRunFileContents read = model::io::readClusterRunFile(native(kept));
        const auto run = workbench_->clusterRun(active);
        QCOMPARE(read.run->info().spec(), run->info().spec());
        QCOMPARE(read.run->info().title, run->info().title);
        QVERIFY(sameLabels(*read.run, *run));
        QCOMPARE(read.run->tracks().trackCount(), run->tracks().trackCount());
        QCOMPARE(read.run->flowGroups().groups().size(), run->flowGroups().groups().size());
        // Stamped for the demo as it is, so it opens on it again.
        QVERIFY2(
            read.stamp.matches(model::io::stampOf(native(kDemo), demoFrames_)),
            read.stamp.describeMismatch(model::io::stampOf(native(kDemo), demoFrames_)).c_str());
    }
};

int main(int argc, char** argv) {
    return tests::runMainWindowTest<OpenResultsTest>(argc, argv);
}

#include "OpenResultsTest.moc"
