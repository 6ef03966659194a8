// Sessions in the real main window, headless (xvfb-run, Mesa llvmpipe): the demo trajectory
// with a cluster run, a frame, a selection of a track, a colouring, ellipsoids, an edited type, a
// slab, anti-aliasing and ambient occlusion settings and a camera, saved and opened in a fresh
// Workbench and window, comes back exactly, the run from its results file (and results of runs
// removed since an earlier save are deleted); a deleted results file is computed again from the
// spec; the autosave keeps a copy that a normal close removes, and a crashed process's autosave is
// offered and restored; closing with unsaved changes asks (Cancel keeps the window, Save writes
// them first); a damaged session is refused with its file and field, and changes nothing; two
// runs come back in the session's order though the second is read first, and the reopened
// session has no unsaved changes. Set
// COALESCE_SCREENSHOT_DIR to keep images of the window (session-*.png).

#include "app/AnalyzeCommand.h"
#include "app/MainWindow.h"
#include "app/SessionAutosave.h"
#include "app/SessionController.h"
#include "model/Workbench.h"
#include "tests/support/ComputedClusterRun.h"
#include "tests/support/MainWindowHarness.h"
#include "views/ParticleView.h"

#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QTest>
#include <memory>

using namespace coalesce;
using Severity = views::LogPanel::Severity;

namespace {

constexpr int kJobTimeoutMs = 180000; // indexing, the first frame and a recomputed run
constexpr std::size_t kFrame = 60;

} // namespace

class SessionTest : public QObject, public tests::MainWindowHarness {
    Q_OBJECT

private:
    QString sessionPath_;
    QString resultsFile_;
    std::shared_ptr<const model::ClusterRun> run_;
    model::Selection selected_;
    views::CameraState camera_;
    model::ParticleType type_;
    views::ParticleView::Slab slab_{true, 0, 0.2, 0.7};
    std::string colouring_;
    model::DiagramState diagram_;

    // A fresh Workbench and window, as after starting Coalesce again, with the session opened
    // and given time to come back whole.
    bool reopenSession() {
        window_.reset();
        workbench_ = std::make_unique<model::Workbench>();
        if (!showNewWindow())
            return false;
        window().openFiles({sessionPath_});
        return tests::eventually(
            [&] {
                const auto active = workbench_->clusterRun(workbench_->activeClusterRun());
                return window().jobs().isIdle() && active && active->info().name == "tw" &&
                       view().frame() && view().colouring().label() == colouring_ &&
                       workbench_->diagramState(workbench_->activeClusterRun()) == diagram_;
            },
            kJobTimeoutMs);
    }

    // Answers the question a close with unsaved changes asks; false when it is not asked.
    bool answerUnsavedDialog(QMessageBox::StandardButton answer) {
        QMessageBox* box = nullptr;
        if (!tests::eventually(
                [&] {
                    return (box = window().findChild<QMessageBox*>("unsavedSessionDialog")) !=
                           nullptr;
                },
                5000))
            return false;
        box->button(answer)->click();
        return true;
    }

    void expectRestored() {
        const model::DataSet* dataSet = workbench_->currentDataSet();
        QVERIFY(dataSet != nullptr);
        QCOMPARE(workbench_->dataSets().size(), 1u);
        QCOMPARE(QDir::cleanPath(QString::fromStdString(dataSet->trajectory().path)),
                 QDir::cleanPath(kDemo));
        QCOMPARE(workbench_->currentFrameIndex(), kFrame);
        QCOMPARE(workbench_->clusterRuns(dataSet->id()).size(), 1u);
        const auto run = workbench_->clusterRun(workbench_->activeClusterRun());
        QCOMPARE(run->info().spec(), run_->info().spec());
        QCOMPARE(run->labels().clusterCount(kFrame), run_->labels().clusterCount(kFrame));
        // The track itself, of the run as it came back, not only its molecules.
        const model::Selection& selection = workbench_->selection();
        QCOMPARE(selection.dataSet, dataSet->id());
        QCOMPARE(selection.origin, model::Selection::Origin::Track);
        QCOMPARE(selection.run, workbench_->activeClusterRun());
        QCOMPARE(selection.tracks, selected_.tracks);
        QCOMPARE(selection.particleIds, selected_.particleIds);
        QVERIFY(view().cameraState() == camera_);
        QVERIFY(view().showClusterEllipsoids());
        QVERIFY(!view().showBox());
        QCOMPARE(dataSet->types()[0], type_);
        QCOMPARE(view().antiAliasing(), views::AntiAliasing::Fxaa);
        QVERIFY(view().slab() == slab_);
        QVERIFY(workbench_->diagramState(workbench_->activeClusterRun()) == diagram_);
        QCOMPARE(view().ambientOcclusion().resolution, 48);
        QCOMPARE(view().ambientOcclusion().strength, 2.5);
        QVERIFY(window().windowTitle().contains(QStringLiteral("analysis.coalesce-session")));
    }

private Q_SLOTS:
    void initTestCase() {
        QVERIFY(startWorkbench("coalesce-session-test"));
        QVERIFY(showNewWindow());
        window().openFiles({kDemo});
        QTRY_VERIFY_WITH_TIMEOUT(window().jobs().isIdle(), kJobTimeoutMs);
        run_ = tests::addComputedRun(*workbench_, "geometric:cutoff=1.5,name=tw");
        QVERIFY(run_ != nullptr);
        workbench_->setCurrentFrameIndex(kFrame);
        QVERIFY(waitForCurrentFrame());
        sessionPath_ = QDir(temp_.path()).filePath("analysis.coalesce-session");
        resultsFile_ = QDir(temp_.path()).filePath("analysis.coalesce-cache/0-0-tw.coalesce-run");
    }

    void cleanupTestCase() {
        window_.reset();
        workbench_.reset();
    }

    void aSavedSessionComesBackInAFreshWindow() {
        auto* colourBy = child<QComboBox>("colourByCombo");
        const int track = colourBy->findText(QStringLiteral("track ("), Qt::MatchStartsWith);
        QVERIFY(track >= 0);
        colourBy->setCurrentIndex(track);
        Q_EMIT colourBy->activated(track);
        colouring_ = view().colouring().label();
        QVERIFY(colouring_.starts_with("track ("));
        window().findChild<QAction*>("clusterEllipsoidsAction")->trigger();
        window().findChild<QAction*>("showBoxAction")->trigger();
        selected_ = model::Selection::ofTracks(workbench_->currentDataSetId(),
                                               workbench_->activeClusterRun(), *run_,
                                               {run_->tracks().trackOf(kFrame, 1)});
        QVERIFY(selected_.particleIds.size() > 1);
        workbench_->setSelection(selected_);
        type_ = workbench_->currentDataSet()->types()[0];
        type_.radius = 0.35;
        type_.colour = {0.2f, 0.6f, 0.4f};
        workbench_->setParticleType(workbench_->currentDataSetId(), 0, type_);
        view().setAntiAliasing(views::AntiAliasing::Fxaa);
        view().setSlab(slab_);
        view().setAmbientOcclusion({false, 48, 2.5});
        camera_ = view().cameraState();
        camera_.yaw += 0.3;
        camera_.distance *= 0.7;
        camera_.projection = views::Projection::Orthographic;
        view().setCameraState(camera_);
        diagram_.order = model::DiagramState::Order::Id;
        diagram_.filter = "min_track_size=4";
        diagram_.movedTracks = {{3, 17.5}};
        diagram_.viewport = model::DiagramViewport{5.0, 50.0, 0.0, 120.0};
        workbench_->setDiagramState(workbench_->activeClusterRun(), diagram_);

        for (const char* name : {"openSessionAction", "saveSessionAction", "saveSessionAsAction"})
            QVERIFY(window().menuBar()->actions()[0]->menu()->actions().contains(
                window().findChild<QAction*>(name)));
        // The results of a run removed since an earlier save.
        const QString stale =
            QDir(temp_.path()).filePath("analysis.coalesce-cache/0-1-old.coalesce-run");
        QVERIFY(QDir().mkpath(QFileInfo(stale).absolutePath()));
        QFile(stale).open(QIODevice::WriteOnly);
        window().sessions().save(sessionPath_);
        QTRY_VERIFY_WITH_TIMEOUT(window().jobs().isIdle(), kJobTimeoutMs);
        QVERIFY(!QFile::exists(stale));
        QVERIFY(QFile::exists(sessionPath_));
        QVERIFY2(QFile::exists(resultsFile_), qPrintable(resultsFile_));
        QVERIFY(!logged(Severity::Info, QStringLiteral("Saved the session to")).isEmpty());
        QVERIFY(window().windowTitle().contains(QStringLiteral("analysis.coalesce-session")));

        QVERIFY(reopenSession());
        expectRestored();
        QVERIFY(!window().sessions().hasUnsavedChanges());
        // The run came from its results file, not from a new computation.
        QVERIFY(logged(Severity::Info, QStringLiteral("computed again")).isEmpty());
        QVERIFY(!logged(Severity::Info, resultsFile_).isEmpty());
        keepWindowScreenshot(QStringLiteral("session-restored.png"));
    }

    void aDeletedResultsFileIsComputedAgainFromTheSpec() {
        QVERIFY(QFile::remove(resultsFile_));
        QVERIFY(reopenSession());
        expectRestored();
        // The same run: every frame's labels agree.
        const auto run = workbench_->clusterRun(workbench_->activeClusterRun());
        for (std::size_t f = 0; f < run_->frameCount(); f += 20)
            QCOMPARE(run->labels().clusterCount(f), run_->labels().clusterCount(f));
    }

    void theAutosaveKeepsACopyAndANormalCloseRemovesIt() {
        QVERIFY(reopenSession());
        app::SessionAutosave& autosave = window().autosave();
        QVERIFY(autosave.path().startsWith(app::SessionAutosave::folder()));
        autosave.saveIfChanged(); // the restore changed everything
        QTRY_VERIFY_WITH_TIMEOUT(window().jobs().isIdle(), kJobTimeoutMs);
        QVERIFY(QFile::exists(autosave.path()));
        const model::io::SessionDocument copy =
            model::io::readSessionFile(autosave.path().toStdString());
        QCOMPARE(copy.dataSets.size(), 1u);
        QCOMPARE(copy.dataSets[0].frame, kFrame);
        QVERIFY(copy.view.camera == camera_);
        // A copy: the session file stays the one File ▸ Save writes, and nothing is logged.
        QCOMPARE(window().sessions().path(), sessionPath_);
        QVERIFY(logged(Severity::Info, QFileInfo(autosave.path()).completeBaseName()).isEmpty());
        // Nothing changed since: no new copy.
        QFile::remove(autosave.path());
        autosave.saveIfChanged();
        QVERIFY(!QFile::exists(autosave.path()));
        autosave.markChanged();
        autosave.saveIfChanged();
        QTRY_VERIFY_WITH_TIMEOUT(window().jobs().isIdle(), kJobTimeoutMs);
        QVERIFY(QFile::exists(autosave.path()));
        // This process runs: its autosave is no orphan.
        QVERIFY(!app::SessionAutosave::orphans().contains(autosave.path()));
        window().close();
        QVERIFY(!QFile::exists(autosave.path()));
    }

    void theAutosaveOfACrashedProcessIsOfferedAndRestored() {
        // What a crashed process (an id no process has) left behind.
        QVERIFY(QDir().mkpath(app::SessionAutosave::folder()));
        const QString orphan =
            QDir(app::SessionAutosave::folder()).filePath("autosave-999999999.coalesce-session");
        QFile::remove(orphan);
        QVERIFY(QFile::copy(sessionPath_, orphan));
        QCOMPARE(app::SessionAutosave::orphans().value(0), orphan);

        window_.reset();
        workbench_ = std::make_unique<model::Workbench>();
        QVERIFY(showNewWindow());
        window().offerRecovery();
        QMessageBox* box = nullptr;
        QVERIFY(tests::eventually(
            [&] { return (box = window().findChild<QMessageBox*>("recoveryDialog")) != nullptr; },
            5000));
        QAbstractButton* restore = nullptr;
        for (QAbstractButton* button : box->buttons())
            if (button->text() == QStringLiteral("Restore"))
                restore = button;
        QVERIFY(restore != nullptr);
        restore->click();
        QVERIFY(tests::eventually(
            [&] {
                const auto active = workbench_->clusterRun(workbench_->activeClusterRun());
                return window().jobs().isIdle() && active && active->info().name == "tw";
            },
            kJobTimeoutMs));
        QCOMPARE(workbench_->currentFrameIndex(), kFrame);
        QVERIFY(view().cameraState() == camera_);
        // Not the session's file: Save asks for a name.
        QVERIFY(window().sessions().path().isEmpty());
        QVERIFY(
            !logged(Severity::Info, QStringLiteral("Restored the autosaved session")).isEmpty());
        // Not in a session file yet: closing asks first.
        QVERIFY(!window().close());
        QVERIFY(answerUnsavedDialog(QMessageBox::Discard));
        QTRY_VERIFY(window().isHidden());
        QVERIFY(!QFile::exists(orphan));
    }

    void closingWithUnsavedChangesAsksAndSaveWritesThemFirst() {
        QVERIFY(reopenSession());
        QVERIFY(!window().sessions().hasUnsavedChanges());
        QVERIFY(window().close()); // nothing to lose: no question
        QVERIFY(reopenSession());
        views::CameraState moved = view().cameraState();
        moved.distance *= 1.5;
        view().setCameraState(moved);
        QVERIFY(window().sessions().hasUnsavedChanges());
        // Cancel keeps the window and the changes.
        QVERIFY(!window().close());
        QVERIFY(answerUnsavedDialog(QMessageBox::Cancel));
        QTest::qWait(100);
        QVERIFY(window().isVisible());
        // Save writes the session, then closes.
        QVERIFY(!window().close());
        QVERIFY(answerUnsavedDialog(QMessageBox::Save));
        QTRY_VERIFY_WITH_TIMEOUT(window().isHidden(), kJobTimeoutMs);
        const model::io::SessionDocument saved =
            model::io::readSessionFile(sessionPath_.toStdString());
        QVERIFY(saved.view.camera == moved);
        camera_ = moved; // what the next reopening restores
    }

    void aDamagedSessionIsRefusedAndChangesNothing() {
        QFile file(sessionPath_);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QByteArray text = file.readAll();
        file.close();
        text.replace("\"frame\": 60", "\"frame\": \"sixty\"");
        QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        file.write(text);
        file.close();

        window_.reset();
        workbench_ = std::make_unique<model::Workbench>();
        QVERIFY(showNewWindow());
        window().openFiles({sessionPath_});
        const QStringList errors = logged(Severity::Error, sessionPath_);
        QCOMPARE(errors.size(), 1);
        QVERIFY2(errors.front().contains(QStringLiteral("dataSets[0].frame")),
                 qPrintable(errors.front()));
        QVERIFY(window().jobs().isIdle());
        QVERIFY(workbench_->dataSets().empty());
    }

    void aSessionWrittenByAnalyzeOpensItsRunsFromTheirResults() {
        const QString session = QDir(temp_.path()).filePath("analyzed.coalesce-session");
        QCOMPARE(
            app::runAnalyzeCommand({kDemo.toStdString(), "--criterion",
                                    "geometric:cutoff=1.5,name=tw", "--criterion", "distance",
                                    "--out", QDir(temp_.path()).filePath("cli").toStdString(),
                                    "--tables", "results", "--session", session.toStdString()}),
            0);
        window_.reset();
        workbench_ = std::make_unique<model::Workbench>();
        QVERIFY(showNewWindow());
        window().openFiles({session});
        QTRY_VERIFY_WITH_TIMEOUT(
            window().jobs().isIdle() && workbench_->currentDataSet() &&
                workbench_->clusterRuns(workbench_->currentDataSetId()).size() == 2,
            kJobTimeoutMs);
        // The session's active run, though the other one came back last.
        QTRY_VERIFY(workbench_->clusterRun(workbench_->activeClusterRun()) &&
                    workbench_->clusterRun(workbench_->activeClusterRun())->info().name == "tw");
        QTRY_VERIFY(view().colouring().label().starts_with("track (geometric"));
        QVERIFY(view().frame() != nullptr);
        QVERIFY(logged(Severity::Info, QStringLiteral("computed again")).isEmpty());
    }

    void severalRunsComeBackInTheSessionsOrder() {
        // The two runs analyze left open, put in the order distance, tw and saved from the
        // window: tw's results file is much the smaller, so it is read first.
        const model::DataSetId dataSet = workbench_->currentDataSetId();
        const std::vector<model::ClusterRunId> runs = workbench_->clusterRuns(dataSet);
        QCOMPARE(runs.size(), 2u);
        const auto tw = workbench_->clusterRun(runs[0]);
        QCOMPARE(tw->info().name, std::string("tw"));
        workbench_->removeClusterRun(runs[0]);
        workbench_->setActiveClusterRun(workbench_->addClusterRun(dataSet, tw));
        const std::vector<std::string> names{workbench_->clusterRun(runs[1])->info().name, "tw"};
        sessionPath_ = QDir(temp_.path()).filePath("two-runs.coalesce-session");
        QVERIFY(window().sessions().save(sessionPath_));
        QTRY_VERIFY_WITH_TIMEOUT(window().jobs().isIdle(), kJobTimeoutMs);

        window_.reset();
        workbench_ = std::make_unique<model::Workbench>();
        QVERIFY(showNewWindow());
        window().openFiles({sessionPath_});
        QTRY_VERIFY_WITH_TIMEOUT(
            window().jobs().isIdle() && workbench_->currentDataSet() &&
                workbench_->clusterRuns(workbench_->currentDataSetId()).size() == 2,
            kJobTimeoutMs);
        std::vector<std::string> restored;
        for (const model::ClusterRunId run :
             workbench_->clusterRuns(workbench_->currentDataSetId()))
            restored.push_back(workbench_->clusterRun(run)->info().name);
        QCOMPARE(restored, names);
        QVERIFY(!window().sessions().hasUnsavedChanges());
    }
};

int main(int argc, char** argv) {
    return tests::runMainWindowTest<SessionTest>(argc, argv);
}

#include "SessionTest.moc"
