// MainWindow's actions: File ▸ Open, Close and Quit and the View menu's camera, display and
// rendering entries with what they switch in the 3D view, and syncing them with the view.
// The rest of the class is in MainWindow.cpp and MainWindowSession.cpp.
#include "app/AmbientOcclusionDialog.h"
#include "app/MainWindow.h"
#include "app/SlabDialog.h"
#include "views/ParticleView.h"

#include <QAction>
#include <QActionGroup>
#include <QSignalBlocker>
#include <QToolButton>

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

    // A checkable entry named `name` (tests and sessions find it by that).
    const auto switchAction = [this](const QString& text, const char* name, const QString& tip) {
        auto* action = new QAction(text, this);
        action->setObjectName(name);
        action->setCheckable(true);
        action->setStatusTip(tip);
        return action;
    };
    showBoxAction_ =
        switchAction(tr("Show &Box"), "showBoxAction", tr("Draw the simulation cell's outline"));
    showBoxAction_->setIcon(icon("box"));
    showBoxAction_->setIconText(tr("Box"));
    connect(showBoxAction_, &QAction::toggled, view_, &views::ParticleView::setShowBox);
    boxAxesAction_ = switchAction(tr("Colour Box &Axes"), "boxAxesAction",
                                  tr("Periodic cell axes in red, green, blue; others grey"));
    connect(boxAxesAction_, &QAction::toggled, view_, &views::ParticleView::setBoxColouredByAxis);
    showLegendAction_ = switchAction(tr("Show Colour &Legend"), "showLegendAction", {});
    showLegendAction_->setIcon(icon("legend"));
    showLegendAction_->setIconText(tr("Legend"));
    connect(showLegendAction_, &QAction::toggled, view_, &views::ParticleView::setShowLegend);
    showAxesAction_ = switchAction(tr("Show A&xes"), "showAxesAction",
                                   tr("The x, y, z directions in the bottom-right corner"));
    connect(showAxesAction_, &QAction::toggled, view_, &views::ParticleView::setShowAxes);
    clusterEllipsoidsAction_ = switchAction(
        tr("Cluster &Ellipsoids"), "clusterEllipsoidsAction",
        tr("Draw each cluster as its ellipsoid instead of its particles (colouring by cluster "
           "or track)"));
    connect(clusterEllipsoidsAction_, &QAction::toggled, view_,
            &views::ParticleView::setShowClusterEllipsoids);
    // On from the start: a new user's first run should show its clusters at once.
    colourByFinishedRunAction_ =
        switchAction(tr("Colour by &Finished Run"), "colourByFinishedRunAction",
                     tr("When a cluster run finishes, colour the particles by its clusters"));
    colourByFinishedRunAction_->setChecked(true);
    velocityArrowsAction_ =
        switchAction(tr("Velocity &Arrows"), "velocityArrowsAction",
                     tr("Draw an arrow along each particle's velocity (frames with velocities)"));
    connect(velocityArrowsAction_, &QAction::toggled, view_,
            &views::ParticleView::setShowVelocityArrows);
    cullingAction_ = switchAction(
        tr("Occlusion &Culling"), "cullingAction",
        tr("Skip grid cells hidden behind others: the same image, faster on dense data"));
    connect(cullingAction_, &QAction::toggled, view_, &views::ParticleView::setOcclusionCulling);
    ambientOcclusionAction_ =
        switchAction(tr("&Ambient Occlusion"), "ambientOcclusionAction",
                     tr("Darken what dense surroundings shut in: shows cavities and depth"));
    connect(ambientOcclusionAction_, &QAction::toggled, this, [this](bool on) {
        views::render::AmbientOcclusionSettings settings = view_->ambientOcclusion();
        settings.enabled = on;
        view_->setAmbientOcclusion(settings);
    });
    ambientOcclusionSettingsAction_ = new QAction(tr("Ambient Occlusion &Settings…"), this);
    ambientOcclusionSettingsAction_->setObjectName("ambientOcclusionSettingsAction");
    connect(ambientOcclusionSettingsAction_, &QAction::triggered, this, [this] {
        auto* dialog = new AmbientOcclusionDialog(view_->ambientOcclusion(), this);
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        connect(dialog, &QDialog::accepted, this,
                [this, dialog] { view_->setAmbientOcclusion(dialog->settings()); });
        dialog->open();
    });
    depthCueingAction_ = switchAction(tr("&Depth Cueing"), "depthCueingAction",
                                      tr("Fade particles towards the background with distance"));
    connect(depthCueingAction_, &QAction::toggled, view_, &views::ParticleView::setDepthCueing);
    imageSpaceNormalsAction_ = switchAction(
        tr("Image-space &Normals"), "imageSpaceNormalsAction",
        tr("Shade particles of a pixel or less by the surface they form, not their own noise"));
    connect(imageSpaceNormalsAction_, &QAction::toggled, view_,
            &views::ParticleView::setImageSpaceNormals);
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
    statisticsAction_ = switchAction(tr("Rendering &Statistics"), "statisticsAction",
                                     tr("Show what each frame draws and how long it takes"));
    connect(statisticsAction_, &QAction::toggled, view_, &views::ParticleView::setShowStatistics);
}

void MainWindow::syncViewActions() {
    QAction* projection = view_->projection() == views::Projection::Perspective
                              ? perspectiveAction_
                              : orthographicAction_;
    projection->setChecked(true);
    projectionButton_->setIcon(projection->icon());
    projectionButton_->setText(projection->text().remove('&'));
    const QSignalBlocker box(showBoxAction_), axes(boxAxesAction_), legend(showLegendAction_),
        gizmo(showAxesAction_), cueing(depthCueingAction_), culling(cullingAction_),
        statistics(statisticsAction_), occlusion(ambientOcclusionAction_),
        ellipsoids(clusterEllipsoidsAction_), arrows(velocityArrowsAction_),
        normals(imageSpaceNormalsAction_);
    showBoxAction_->setChecked(view_->showBox());
    boxAxesAction_->setChecked(view_->boxColouredByAxis());
    showLegendAction_->setChecked(view_->showLegend());
    showAxesAction_->setChecked(view_->showAxes());
    depthCueingAction_->setChecked(view_->depthCueing());
    imageSpaceNormalsAction_->setChecked(view_->imageSpaceNormals());
    cullingAction_->setChecked(view_->occlusionCulling());
    statisticsAction_->setChecked(view_->showStatistics());
    ambientOcclusionAction_->setChecked(view_->ambientOcclusion().enabled);
    clusterEllipsoidsAction_->setChecked(view_->showClusterEllipsoids());
    velocityArrowsAction_->setChecked(view_->showVelocityArrows());
}

} // namespace coalesce::app
