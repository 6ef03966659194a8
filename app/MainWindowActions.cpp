// MainWindow's actions: File ▸ Open, Close and Quit, Edit ▸ Undo / Redo, the View menu's camera
// entries, its on/off settings (ViewSettingsActions) and the dialogs for the others.
// The rest of the class is in MainWindow.cpp and MainWindowSession.cpp.
#include "app/AmbientOcclusionDialog.h"
#include "app/ClusterAnalysisController.h"
#include "app/EditHistory.h"
#include "app/MainWindow.h"
#include "app/SlabDialog.h"
#include "app/ViewSettingsActions.h"
#include "views/ClusterRunPanel.h"
#include "views/DataSetPanel.h"
#include "views/ParticleView.h"

#include <QAction>
#include <QActionGroup>
#include <QToolButton>
#include <tuple>

namespace coalesce::app {

void MainWindow::createActions() {
    openAction_ = new QAction(icon("open"), tr("&Open…"), this);
    openAction_->setObjectName("openAction");
    openAction_->setShortcut(QKeySequence::Open);
    openAction_->setStatusTip(tr("Open trajectory files (LAMMPS dump, XYZ, GRO, MMPLD, ...)"));
    connect(openAction_, &QAction::triggered, this, &MainWindow::showOpenDialog);

    closeDataSetAction_ = new QAction(tr("&Close Data Set"), this);
    closeDataSetAction_->setObjectName("closeDataSetAction");
    closeDataSetAction_->setShortcut(QKeySequence::Close);
    connect(closeDataSetAction_, &QAction::triggered, this,
            [this] { workbench_.removeDataSet(workbench_.currentDataSetId()); });

    quitAction_ = new QAction(tr("&Quit"), this);
    quitAction_->setShortcut(QKeySequence::Quit);
    quitAction_->setMenuRole(QAction::QuitRole);
    connect(quitAction_, &QAction::triggered, this, &QWidget::close);

    // The view's own keys (F, O, 1..6) act while it has focus; these actions give them a
    // menu entry and the same keys there.
    const auto viewAction = [this](const QIcon& i, const QString& text, const QKeySequence& key) {
        auto* action = new QAction(i, text, this);
        action->setShortcut(key);
        action->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        view_->addAction(action);
        return action;
    };
    projectionGroup_ = new QActionGroup(this);
    perspectiveAction_ = viewAction(icon("perspective"), tr("&Perspective"), {});
    orthographicAction_ = viewAction(icon("orthographic"), tr("&Orthographic"), {});
    for (QAction* action : {perspectiveAction_, orthographicAction_}) {
        action->setCheckable(true);
        projectionGroup_->addAction(action);
    }
    perspectiveAction_->setStatusTip(tr("Perspective projection (O toggles)"));
    orthographicAction_->setStatusTip(tr("Orthographic projection: sizes do not shrink with "
                                         "depth (O toggles)"));
    connect(perspectiveAction_, &QAction::triggered, this,
            [this] { view_->setProjection(views::Projection::Perspective); });
    connect(orthographicAction_, &QAction::triggered, this,
            [this] { view_->setProjection(views::Projection::Orthographic); });

    fitAction_ = viewAction(icon("fit"), tr("&Fit to Data"), Qt::Key_F);
    fitAction_->setIconText(tr("Fit"));
    fitAction_->setStatusTip(tr("Show the whole box and all particles"));
    connect(fitAction_, &QAction::triggered, view_, &views::ParticleView::fitToData);

    const struct {
        views::ViewPreset preset;
        const char* text;
    } presets[] = {
        {views::ViewPreset::AlongPlusX, QT_TR_NOOP("Along +x")},
        {views::ViewPreset::AlongMinusX, QT_TR_NOOP("Along −x")},
        {views::ViewPreset::AlongPlusY, QT_TR_NOOP("Along +y")},
        {views::ViewPreset::AlongMinusY, QT_TR_NOOP("Along −y")},
        {views::ViewPreset::AlongPlusZ, QT_TR_NOOP("Along +z")},
        {views::ViewPreset::AlongMinusZ, QT_TR_NOOP("Along −z (top)")},
    };
    for (int i = 0; i < 6; ++i) {
        QAction* action = viewAction({}, tr(presets[i].text), QKeySequence(Qt::Key_1 + i));
        connect(action, &QAction::triggered, this,
                [this, preset = presets[i].preset] { view_->setViewPreset(preset); });
        presetActions_.push_back(action);
    }

    viewSettings_ = new ViewSettingsActions(*view_, *edits_, this);
    for (const auto& [key, name, text] : {std::tuple{"showBox", "box", tr("Box")},
                                          std::tuple{"showLegend", "legend", tr("Legend")}}) {
        viewSettings_->action(key)->setIcon(icon(name)); // on the toolbar
        viewSettings_->action(key)->setIconText(text);
    }
    ambientOcclusionSettingsAction_ = new QAction(tr("Ambient Occlusion &Settings…"), this);
    ambientOcclusionSettingsAction_->setObjectName("ambientOcclusionSettingsAction");
    connect(ambientOcclusionSettingsAction_, &QAction::triggered, this, [this] {
        auto* dialog = new AmbientOcclusionDialog(view_->ambientOcclusion(), this);
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        connect(dialog, &QDialog::accepted, this, [this, dialog] {
            const views::render::AmbientOcclusionSettings chosen = dialog->settings();
            model::ViewSettings settings = view_->viewSettings();
            settings.ambientOcclusion = chosen.enabled;
            settings.occlusionResolution = chosen.resolution;
            settings.occlusionStrength = chosen.strength;
            edits_->setViewSettings(tr("Ambient Occlusion Settings"), settings);
        });
        dialog->open();
    });
    slabAction_ = new QAction(tr("S&lab…"), this);
    slabAction_->setObjectName("slabAction");
    slabAction_->setStatusTip(tr("Show only a slab of the data, to look inside a dense block"));
    connect(slabAction_, &QAction::triggered, this, [this] {
        if (!slabDialog_) {
            slabDialog_ = new SlabDialog(view_->slab(), this);
            connect(slabDialog_, &SlabDialog::slabChanged, view_, &views::ParticleView::setSlab);
        }
        slabDialog_->show();
        slabDialog_->raise();
    });
}

void MainWindow::createEditActions() {
    QUndoStack& stack = edits_->stack();
    // The texts name the step: "Undo Depth Cueing".
    undoAction_ = stack.createUndoAction(this, tr("&Undo"));
    undoAction_->setObjectName("undoAction");
    undoAction_->setShortcut(QKeySequence::Undo);
    redoAction_ = stack.createRedoAction(this, tr("&Redo"));
    redoAction_->setObjectName("redoAction");
    redoAction_->setShortcut(QKeySequence::Redo);
    connect(edits_, &EditHistory::failed, this,
            [this](const QString& message) { report(views::LogPanel::Severity::Error, message); });

    // The panels ask; the history applies. New edits are one line here each.
    connect(dataSetPanel_, &views::DataSetPanel::particleTypeEdited, edits_,
            &EditHistory::setParticleType);
    connect(clusterRunPanel_, &views::ClusterRunPanel::activeRunRequested, edits_,
            &EditHistory::setActiveClusterRun);
    connect(clusterRunPanel_, &views::ClusterRunPanel::runRemovalRequested, edits_,
            &EditHistory::removeClusterRun);
    // Runs a session or results file brings back are what was opened, not an edit.
    connect(clusterAnalysis_, &ClusterAnalysisController::runsAdded, edits_,
            [this](const std::vector<model::ClusterRunId>& runs, model::ClusterRunId activeBefore,
                   const model::ComparisonSetup& comparisonBefore,
                   ClusterAnalysisController::Origin origin) {
                if (origin == ClusterAnalysisController::Origin::User)
                    edits_->noteAddedClusterRuns(runs, activeBefore, comparisonBefore);
            });
    // Opening a file or a session starts a new history: the steps before it refer to what the
    // Workbench held then, and undoing them across the opening would mix the two. Closing a
    // data set ends the steps that refer to it (its types, runs and selection are gone).
    for (const auto signal : {&model::Workbench::dataSetAdded, &model::Workbench::dataSetRemoved})
        connect(&workbench_, signal, &stack, &QUndoStack::clear);
}

void MainWindow::syncViewActions() {
    QAction* projection = view_->projection() == views::Projection::Perspective
                              ? perspectiveAction_
                              : orthographicAction_;
    projection->setChecked(true);
    projectionButton_->setIcon(projection->icon());
    projectionButton_->setText(projection->text().remove('&'));
}

} // namespace coalesce::app
