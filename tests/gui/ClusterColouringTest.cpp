// Drives the real main window headless (xvfb-run, Mesa llvmpipe) with the demo trajectory
// and a geometric cluster run computed in the test: colours by track with vapour hidden and
// dimmed and checks the 3D view's pixels against the camera's projection (track colours
// where cluster particles lie in front, background where hidden vapour was, near-background
// where dimmed vapour is), then the Clusters table (rows, largest first, Ctrl+C as CSV) and
// the fallback to type colours without an active run; a picked particle is described with its
// cluster in the run, a clicked cluster ellipsoid selects and describes its cluster. The View
// menu colours the ellipsoids by tendency in colours the user chooses (an undoable step) and
// draws the flow groups the run's diagram filter shows as arrows.
// Set COALESCE_SCREENSHOT_DIR to keep images of the window (clusters-*.png).

#include "app/EditHistory.h"
#include "app/MainWindow.h"
#include "app/ParticleDescription.h"
#include "app/ShownFlowGroups.h"
#include "model/Workbench.h"
#include "tests/support/ComputedClusterRun.h"
#include "tests/support/LitColour.h"
#include "tests/support/MainWindowHarness.h"
#include "views/ClusterTableModel.h"
#include "views/Colouring.h"
#include "views/ParticleView.h"

#include <QAbstractItemModel>
#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QColorDialog>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QMenu>
#include <QStatusBar>
#include <QTableView>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

using namespace coalesce;
using tests::pixelAt;
using tests::ProjectedParticle;
using tests::showsColour;
using views::Colouring;
using views::VapourStyle;

namespace {

constexpr int kJobTimeoutMs = 120000; // indexing, inflating and the first frame
constexpr std::size_t kFrame = 100;   // the last frame: the most clusters

// Largest channel difference, 0..255.
int channelDistance(QRgb pixel, const QColor& colour) {
    return std::max({std::abs(qRed(pixel) - colour.red()), std::abs(qGreen(pixel) - colour.green()),
                     std::abs(qBlue(pixel) - colour.blue())});
}

} // namespace

class ClusterColouringTest : public QObject, public tests::MainWindowHarness {
    Q_OBJECT

private:
    std::shared_ptr<const model::ClusterRun> run_;
    model::ClusterRunId runId_ = model::kNoClusterRun;

    void keepScreenshot(const QString& tag) {
        keepWindowScreenshot(QStringLiteral("clusters-%1.png").arg(tag));
    }

    // Whether no particle of `others` that is nearer covers the centre of `p` on screen.
    static bool inFront(const ProjectedParticle& p, const std::vector<ProjectedParticle>& others) {
        return std::none_of(others.begin(), others.end(), [&](const ProjectedParticle& q) {
            return q.index != p.index && q.depth < p.depth &&
                   glm::length(q.centre - p.centre) < q.radiusPixels + 1.0;
        });
    }

    static bool inLegendCorner(const QImage& image, const glm::dvec2& p) {
        return p.x > image.width() - 340 && p.y < 360;
    }

    std::vector<std::uint32_t> trackCategories() {
        const auto categories =
            Colouring::byClusters(Colouring::Source::Track, "").categories(*view().frame(), *run_);
        if (!categories)
            QTest::qFail("the shown frame is not in the run", __FILE__, __LINE__);
        return categories.value_or(std::vector<std::uint32_t>{});
    }

    // A grab once the view shows what the window last asked for (the first frame after a
    // change may still be on its way).
    QImage grabView() {
        QImage image;
        tests::eventually(
            [&] {
                image = view().grabFramebuffer();
                return !image.isNull();
            },
            kRenderTimeoutMs);
        return image;
    }

private Q_SLOTS:
    void initTestCase() {
        QVERIFY(startWorkbench("coalesce-cluster-colouring-test"));
        QVERIFY(showNewWindow());
        window().openFiles({kDemo});
        QTRY_VERIFY_WITH_TIMEOUT(window().jobs().isIdle(), kJobTimeoutMs);
        run_ = tests::addComputedRun(*workbench_, "geometric:cutoff=1.5,name=tw");
        QVERIFY(run_ != nullptr);
        QVERIFY(run_->labels().clusterCount(kFrame) > 3);
        runId_ = workbench_->activeClusterRun();
        // A new run starts background work (its artefacts), whose status shows in the status
        // bar and so resizes the view for a moment: the pixels are read once it is done.
        QTRY_VERIFY_WITH_TIMEOUT(window().jobs().isIdle(), kJobTimeoutMs);
        workbench_->setCurrentFrameIndex(kFrame);
        QVERIFY(waitForCurrentFrame());
        view().setShowBox(false); // its edges would cross the background samples
    }

    void cleanupTestCase() {
        window_.reset();
        workbench_.reset();
    }

    void theColourMenuOffersClusterAndTrackOfTheActiveRun() {
        auto* colourBy = child<QComboBox>("colourByCombo");
        const QString title = QString::fromStdString(run_->info().title);
        QVERIFY(colourBy->findText(QStringLiteral("cluster (%1)").arg(title)) >= 0);
        QVERIFY(colourBy->findText(QStringLiteral("track (%1)").arg(title)) >= 0);
        QCOMPARE(colourBy->currentText(), QStringLiteral("type"));
        QVERIFY(!child<QComboBox>("vapourCombo")->isEnabled());
    }

    void trackColouringWithHiddenVapourDrawsOnlyClustersInTheirTrackColours() {
        QVERIFY(chooseEntry(child<QComboBox>("colourByCombo"), QStringLiteral("track (")));
        QVERIFY(chooseEntry(child<QComboBox>("vapourCombo"), QStringLiteral("Hide")));
        QCOMPARE(view().colouring().source, Colouring::Source::Track);
        QCOMPARE(view().colouring().vapour, VapourStyle::Hide);
        QCOMPARE(view().shownClusterCount(),
                 std::optional<std::size_t>(run_->labels().clusterCount(kFrame)));

        const QImage image = grabView();
        const std::vector<std::uint32_t> categories = trackCategories();
        std::vector<ProjectedParticle> clusters, vapour;
        for (const ProjectedParticle& p : projectParticles(image, 1))
            (categories[p.index] != 0 ? clusters : vapour).push_back(p);
        QVERIFY(!clusters.empty() && clusters.front().radiusPixels > 2.5);

        int coloured = 0;
        for (const ProjectedParticle& p : clusters) {
            if (!inFront(p, clusters) || inLegendCorner(image, p.centre))
                continue;
            const QRgb pixel = pixelAt(image, p.centre);
            const glm::vec3 expected = Colouring::categoryColour(categories[p.index]);
            QVERIFY2(
                showsColour(pixel, expected),
                qPrintable(QStringLiteral("particle %1: rgb(%2, %3, %4), track colour %5")
                               .arg(p.index)
                               .arg(qRed(pixel))
                               .arg(qGreen(pixel))
                               .arg(qBlue(pixel))
                               .arg(QColor::fromRgbF(expected.r, expected.g, expected.b).name())));
            ++coloured;
        }
        QVERIFY2(coloured >= 20, qPrintable(QString::number(coloured)));

        int empty = 0;
        for (const ProjectedParticle& p : vapour) {
            const bool covered = std::any_of(clusters.begin(), clusters.end(), [&](const auto& q) {
                return glm::length(q.centre - p.centre) < q.radiusPixels + 3.0;
            });
            if (covered || inLegendCorner(image, p.centre))
                continue;
            QVERIFY2(channelDistance(pixelAt(image, p.centre), view().backgroundColour()) <= 3,
                     qPrintable(QStringLiteral("hidden vapour particle %1 is drawn").arg(p.index)));
            ++empty;
        }
        QVERIFY2(empty > 500, qPrintable(QString::number(empty)));
        keepScreenshot("track-hide");
    }

    void dimmedVapourLiesCloseToTheBackground() {
        // The same vapour particles, in front of everything, shown and then dimmed.
        QVERIFY(chooseEntry(child<QComboBox>("vapourCombo"), QStringLiteral("Show")));
        const QImage shown = grabView();
        keepScreenshot("track-show"); // vapour in its grey beside the track colours
        QVERIFY(chooseEntry(child<QComboBox>("vapourCombo"), QStringLiteral("Dim")));
        QCOMPARE(view().colouring().vapour, VapourStyle::Dim);
        const QImage dimmed = grabView();
        const std::vector<std::uint32_t> categories = trackCategories();
        const std::vector<ProjectedParticle> all = projectParticles(dimmed, 1);
        const QColor background = view().backgroundColour();
        int checked = 0;
        for (std::size_t k = 0; k < all.size(); k += 5) {
            const ProjectedParticle& p = all[k];
            if (categories[p.index] != 0 || !inFront(p, all) || inLegendCorner(dimmed, p.centre))
                continue;
            const int before = channelDistance(pixelAt(shown, p.centre), background);
            const int after = channelDistance(pixelAt(dimmed, p.centre), background);
            QVERIFY2(after <= 55 && after * 4 < before,
                     qPrintable(QStringLiteral("vapour particle %1: %2 from the background shown, "
                                               "%3 dimmed")
                                    .arg(p.index)
                                    .arg(before)
                                    .arg(after)));
            ++checked;
        }
        QVERIFY2(checked >= 50, qPrintable(QString::number(checked)));
        keepScreenshot("track-dim");
    }

    void theViewMenuTogglesClusterEllipsoidsInPlaceOfTheClusters() {
        auto* action = window().findChild<QAction*>("clusterEllipsoidsAction");
        QVERIFY(action != nullptr);
        const QList<QAction*> viewMenu = menuEntries("&View");
        QVERIFY(viewMenu.contains(action));
        QVERIFY(action->isCheckable() && !action->isChecked()); // off by default
        QCOMPARE(view().clusterEllipsoidCount(), 0u);

        action->trigger();
        QVERIFY(view().showClusterEllipsoids());
        QCOMPARE(view().clusterEllipsoidCount(), run_->labels().clusterCount(kFrame));
        // The largest cluster's centre shows its track colour, in front of the dimmed vapour.
        const model::ClusterProperties& properties = run_->properties(kFrame);
        const auto largest =
            std::max_element(properties.clusters().begin(), properties.clusters().end(),
                             [](const auto& a, const auto& b) { return a.size < b.size; });
        const std::uint32_t track = run_->tracks().tracksOfFrame(kFrame)[largest->cluster - 1];
        const QImage image = grabView();
        const glm::dvec3 centre = view().camera().project(largest->centre);
        const QRgb pixel = image.pixel(int(centre.x), int(centre.y));
        QVERIFY2(showsColour(pixel, Colouring::categoryColour(track + 1)),
                 qPrintable(QStringLiteral("rgb(%1, %2, %3)")
                                .arg(qRed(pixel))
                                .arg(qGreen(pixel))
                                .arg(qBlue(pixel))));
        keepScreenshot("track-ellipsoids");

        // A click there selects the cluster's members and describes the cluster.
        const double ratio = view().devicePixelRatioF();
        QTest::mouseClick(&view(), Qt::LeftButton, Qt::NoModifier,
                          QPoint(int(centre.x / ratio), int(centre.y / ratio)));
        const auto frame = view().frame();
        const std::vector<std::uint32_t> labels = run_->labels().labelsFor(kFrame, frame->ids);
        std::vector<std::int64_t> members;
        for (std::size_t i = 0; i < labels.size(); ++i)
            if (labels[i] == largest->cluster)
                members.push_back(frame->ids[i]);
        std::sort(members.begin(), members.end());
        const model::Selection& selection = workbench_->selection();
        QCOMPARE(selection.origin, model::Selection::Origin::Cluster);
        QCOMPARE(selection.particleIds, members);
        QCOMPARE(view().selectedClusterEllipsoids().size(), 1u);
        QVERIFY2(window().statusBar()->currentMessage().startsWith(
                     QStringLiteral("tw: cluster %1 · %2 particles")
                         .arg(largest->cluster)
                         .arg(largest->size)),
                 qPrintable(window().statusBar()->currentMessage()));
        keepScreenshot("cluster-picked");
        workbench_->setSelection({});

        action->trigger();
        QVERIFY(!view().showClusterEllipsoids());
        QCOMPARE(view().clusterEllipsoidCount(), 0u);
    }

    void theViewMenuColoursEllipsoidsByTendencyInColoursTheUserChooses() {
        auto* ellipsoids = window().findChild<QAction*>("clusterEllipsoidsAction");
        auto* tendency = window().findChild<QAction*>("tendencyColoursAction");
        auto* colours = window().findChild<QMenu*>("tendencyColoursMenu");
        QVERIFY(ellipsoids && tendency && colours);
        QVERIFY(menuEntries("&View").contains(tendency));
        QVERIFY(menuEntries("&View").contains(colours->menuAction()));
        QVERIFY(tendency->isCheckable() && !tendency->isChecked()); // off by default
        QStringList names;
        for (const QAction* action : colours->actions())
            names << action->objectName();
        QCOMPARE(names, (QStringList{"steadyColourAction", "growingColourAction",
                                     "decayingColourAction"}));

        ellipsoids->trigger();
        tendency->trigger();
        QVERIFY(view().tendencyColours());
        // The largest cluster's centre shows the colour of its growth since frame 99.
        const model::ClusterProperties& properties = run_->properties(kFrame);
        const auto largest =
            std::max_element(properties.clusters().begin(), properties.clusters().end(),
                             [](const auto& a, const auto& b) { return a.size < b.size; });
        const glm::vec3 expected =
            views::tendencyColour(views::growthRate(*run_, kFrame, largest->cluster),
                                  views::TendencyColours::of(view().viewSettings()));
        const QImage image = grabView();
        const glm::dvec3 centre = view().camera().project(largest->centre);
        const QRgb pixel = image.pixel(int(centre.x), int(centre.y));
        QVERIFY2(showsColour(pixel, expected), qPrintable(tests::describePixel(pixel)));
        keepScreenshot("tendency");

        // Choosing a colour in the dialog is one step, which undo takes back.
        colours->actions()[1]->trigger();
        QColorDialog* dialog = nullptr;
        QTRY_VERIFY((dialog = window().findChild<QColorDialog*>("viewColourDialog")) != nullptr);
        dialog->setCurrentColor(QColor(20, 60, 230));
        dialog->accept();
        QCOMPARE(model::hexColour(view().viewSettings().growingColour), std::string("143ce6"));
        QUndoStack& steps = window().edits().stack();
        QCOMPARE(steps.undoText(), QStringLiteral("Growing Colour"));
        steps.undo();
        QCOMPARE(view().viewSettings().growingColour, model::ViewSettings{}.growingColour);

        tendency->trigger();
        ellipsoids->trigger();
        QVERIFY(!view().tendencyColours() && !view().showClusterEllipsoids());
    }

    void flowGroupArrowsShowTheGroupsTheRunsDiagramFilterKeeps() {
        auto* arrows = window().findChild<QAction*>("flowArrowsAction");
        QVERIFY(arrows != nullptr);
        QVERIFY(menuEntries("&View").contains(arrows));
        QVERIFY(arrows->isCheckable() && !arrows->isChecked()); // off by default
        const std::vector<std::uint32_t> shown =
            app::shownFlowGroups(*run_, workbench_->diagramState(runId_));
        QVERIFY(!shown.empty());
        QCOMPARE(view().shownFlowGroups(), shown);
        arrows->trigger();
        QVERIFY(view().showFlowGroupArrows());
        // At the frame with the most shown groups on their way, one arrow each.
        const auto onTheirWay = [&](std::size_t frame) {
            std::size_t n = 0;
            for (const std::uint32_t g : shown) {
                const model::FlowGroup group = run_->flowGroups().group(g);
                const model::FlowGroupPlace& place = run_->flowGroupPositions()[g];
                n += group.fromFrame <= frame && frame <= group.toFrame &&
                     place.arrival != place.departure;
            }
            return n;
        };
        std::size_t busiest = 0;
        for (std::size_t f = 0; f < run_->frameCount(); ++f)
            if (onTheirWay(f) > onTheirWay(busiest))
                busiest = f;
        QVERIFY(onTheirWay(busiest) > 5);
        workbench_->setCurrentFrameIndex(busiest);
        QVERIFY(waitForCurrentFrame());
        grabView();
        QCOMPARE(view().flowGroupArrowCount(), onTheirWay(busiest));
        keepScreenshot("flow-arrows");

        // The diagram's filter decides: a stricter one shows none.
        model::DiagramState strict = workbench_->diagramState(runId_);
        strict.filter = "min_track_size=1000000";
        workbench_->setDiagramState(runId_, strict);
        QVERIFY(view().shownFlowGroups().empty());
        grabView();
        QCOMPARE(view().flowGroupArrowCount(), 0u);
        workbench_->setDiagramState(runId_, {});
        QCOMPARE(view().shownFlowGroups(), shown);

        arrows->trigger();
        workbench_->setCurrentFrameIndex(kFrame);
        QVERIFY(waitForCurrentFrame());
    }

    void theClusterTableListsTheClustersOfTheShownFrameLargestFirst() {
        auto* dock = child<QDockWidget>("clusterTableDock");
        const QList<QAction*> viewMenu = menuEntries("&View");
        QVERIFY(viewMenu.contains(dock->toggleViewAction()));
        dock->raise();
        auto* table = child<QTableView>("clusterTable");
        const QAbstractItemModel* rows = table->model();
        QTRY_VERIFY_WITH_TIMEOUT(table->isVisible(), kRenderTimeoutMs);
        const model::ClusterProperties& properties = run_->properties(kFrame);
        QCOMPARE(rows->rowCount(), static_cast<int>(properties.clusterCount()));
        std::uint32_t largest = 0;
        for (const model::ClusterRecord& r : properties.clusters())
            largest = std::max(largest, r.size);
        const auto sizeAt = [&](int row) {
            return rows->data(rows->index(row, views::ClusterTableModel::SizeColumn)).toUInt();
        };
        QCOMPARE(sizeAt(0), largest);
        for (int row = 1; row < rows->rowCount(); ++row)
            QVERIFY(sizeAt(row - 1) >= sizeAt(row));
        QVERIFY(child<QLabel>("clusterTableCaption")
                    ->text()
                    .startsWith(QString::fromStdString(run_->info().title)));

        table->setFocus();
        table->selectRow(0);
        QTest::keySequence(table, QKeySequence::Copy);
        const QStringList lines = QApplication::clipboard()->text().split('\n', Qt::SkipEmptyParts);
        QVERIFY2(lines.size() == 2, qPrintable(QApplication::clipboard()->text()));
        QVERIFY(lines[0].startsWith(QStringLiteral("cluster,track,size,")));
        QCOMPARE(lines[1].split(',')[2], QString::number(largest));
        keepScreenshot("table");

        workbench_->setCurrentFrameIndex(kFrame - 40);
        QTRY_COMPARE_WITH_TIMEOUT(rows->rowCount(),
                                  static_cast<int>(run_->properties(kFrame - 40).clusterCount()),
                                  kRenderTimeoutMs);
        workbench_->setCurrentFrameIndex(kFrame);
        QTRY_COMPARE_WITH_TIMEOUT(rows->rowCount(), static_cast<int>(properties.clusterCount()),
                                  kRenderTimeoutMs);
    }

    void aPickedParticleIsDescribedWithItsClusterInTheRun() {
        const auto frame = view().frame();
        const auto runFrame = run_->frameOfTimestep(frame->timestep);
        QVERIFY(runFrame);
        const std::vector<std::uint32_t> labels = run_->labels().labelsFor(*runFrame, frame->ids);
        const auto clustered =
            std::find_if(labels.begin(), labels.end(), [](std::uint32_t l) { return l != 0; });
        const auto vapour = std::find(labels.begin(), labels.end(), 0u);
        QVERIFY(clustered != labels.end() && vapour != labels.end());
        const auto describe = [&](auto label) {
            return app::describeParticle(*workbench_, workbench_->currentDataSetId(), *frame,
                                         std::size_t(label - labels.begin()));
        };
        const QStringList parts = describe(clustered);
        QCOMPARE(parts.front(),
                 QStringLiteral("ID %1").arg(frame->ids[std::size_t(clustered - labels.begin())]));
        QVERIFY2(parts.contains(QStringLiteral("tw: cluster %1").arg(*clustered)),
                 qPrintable(parts.join(QStringLiteral(" · "))));
        QVERIFY(std::any_of(parts.begin(), parts.end(), [](const QString& part) {
            return part.startsWith(QStringLiteral("velocity ("));
        }));
        QVERIFY(describe(vapour).contains(QStringLiteral("tw: no cluster")));
    }

    void withoutAnActiveRunTheViewFallsBackToTypesAndTheTableSaysSo() {
        workbench_->setActiveClusterRun(model::kNoClusterRun);
        auto* colourBy = child<QComboBox>("colourByCombo");
        QCOMPARE(colourBy->findText(QStringLiteral("track ("), Qt::MatchStartsWith), -1);
        QCOMPARE(view().colouring().source, Colouring::Source::Type);
        QVERIFY(!view().shownClusterCount().has_value());
        QVERIFY(!child<QComboBox>("vapourCombo")->isEnabled());
        QVERIFY(child<QLabel>("clusterTableEmptyHint")->isVisible());
        QVERIFY(child<QLabel>("clusterTableEmptyHint")->text().contains("No cluster run"));

        // Making the run active again offers track colouring again.
        workbench_->setActiveClusterRun(runId_);
        QVERIFY(chooseEntry(colourBy, QStringLiteral("track (")));
        QCOMPARE(view().shownClusterCount(),
                 std::optional<std::size_t>(run_->labels().clusterCount(kFrame)));
    }
};

int main(int argc, char** argv) {
    return tests::runMainWindowTest<ClusterColouringTest>(argc, argv);
}

#include "ClusterColouringTest.moc"
