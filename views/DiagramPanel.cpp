#include "views/DiagramPanel.h"

#include "model/DiagramFilter.h"
#include "model/DiagramStackRuns.h"
#include "model/data/Error.h"
#include "views/DiagramDecorations.h"
#include "views/DiagramExport.h"
#include "views/DiagramStyle.h"
#include "views/ParameterEditor.h"
#include "views/RunPalette.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QScopedValueRollback>
#include <QScrollArea>
#include <QToolButton>
#include <QToolTip>
#include <QVBoxLayout>
#include <algorithm>

namespace coalesce::views {
namespace {

const QString kFilterOwner = QStringLiteral("diagram filter");

// The filter's defaults as canonical text: the state keeps them as "", so that an edit back
// to the defaults is no change.
const QString& defaultFilterText() {
    static const QString text = QString::fromStdString(
        model::formatParameters(model::DiagramFilter::parameters(),
                                model::parseParameters(model::DiagramFilter::parameters(), "",
                                                       kFilterOwner.toStdString())));
    return text;
}

} // namespace

DiagramPanel::DiagramPanel(model::Workbench& workbench, QWidget* parent)
    : QWidget(parent), workbench_(workbench), stack_(new DiagramStack(this)),
      filter_(new ParameterEditor(this)), order_(new QComboBox(this)),
      connectedOnly_(new QCheckBox(tr("Connected only"), this)),
      alignToFirst_(new QCheckBox(tr("Align to first run"), this)),
      reset_(makeButton("diagramResetMovesButton", tr("Reset Lines"),
                        tr("Put every line you moved back where the order puts it"))),
      export_(makeButton("diagramExportButton", tr("Export"),
                         tr("Save the diagram as SVG or PDF (vectors) or PNG"))),
      legend_(makeButton("diagramLegendButton", tr("Legend"),
                         tr("Show what thickness, colours, ends, dots and ticks mean"))),
      caption_(new QLabel(this)) {
    stack_->setObjectName("diagramStack");
    filter_->setObjectName("diagramFilter");
    filter_->setDeclarations(model::DiagramFilter::parameters(), kFilterOwner);
    order_->setObjectName("diagramOrderCombo");
    order_->addItem(tr("Layout"), int(model::DiagramState::Order::Layout));
    order_->addItem(tr("Track ID"), int(model::DiagramState::Order::Id));
    order_->setToolTip(tr("Line order: few crossings (Layout) or by track ID"));
    connectedOnly_->setObjectName("diagramConnectedOnly");
    connectedOnly_->setToolTip(tr("Selected and connected only: show only the selected tracks "
                                  "and those that exchange molecules with them"));
    alignToFirst_->setObjectName("diagramAlignToFirst");
    alignToFirst_->setToolTip(tr("Lay out every stacked run with the first run's line order as "
                                 "the constraint, so that matching clusters line up"));
    caption_->setObjectName("diagramCaption");
    caption_->setTextInteractionFlags(Qt::TextSelectableByMouse);

    QToolButton* fit = makeButton("diagramFitButton", tr("Fit"), tr("Show the whole diagram (F)"));
    connect(fit, &QToolButton::clicked, stack_, &DiagramStack::fit);
    connect(reset_, &QToolButton::clicked, this, [this] {
        if (run_ != model::kNoClusterRun)
            Q_EMIT resetMovesRequested(run_);
    });
    auto* exportMenu = new QMenu(export_);
    exportMenu->addAction(tr("Visible Part…"), this, [this] { showExportDialog(false); });
    exportMenu->addAction(tr("Whole Diagram…"), this, [this] { showExportDialog(true); });
    export_->setMenu(exportMenu);
    export_->setPopupMode(QToolButton::InstantPopup);
    legend_->setCheckable(true);
    legend_->setChecked(true);
    connect(legend_, &QToolButton::toggled, stack_, &DiagramStack::setLegendVisible);
    QToolButton* help = makeButton("diagramHelpButton", tr("?"), EvolutionDiagram::gestureHelp());
    connect(help, &QToolButton::clicked, help, [help] {
        QToolTip::showText(help->mapToGlobal(QPoint(0, help->height())), help->toolTip(), help);
    });
    stack_->setWhatsThis(EvolutionDiagram::gestureHelp());

    auto* bar = new QHBoxLayout;
    bar->setContentsMargins(0, 0, 0, 0);
    bar->addWidget(caption_, 1);
    bar->addWidget(new QLabel(tr("Order"), this));
    bar->addWidget(order_);
    bar->addWidget(connectedOnly_);
    bar->addWidget(alignToFirst_);
    for (QToolButton* button : {fit, reset_, legend_, export_, help})
        bar->addWidget(button);

    auto* filterBox = new QGroupBox(tr("Filter"), this);
    auto* filterLayout = new QVBoxLayout(filterBox);
    filterLayout->addWidget(filter_);
    filterLayout->addStretch(1);
    auto* side = new QScrollArea(this);
    side->setWidget(filterBox);
    side->setWidgetResizable(true);
    side->setFrameShape(QFrame::NoFrame);
    side->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    side->setMinimumSize(250, 40); // scrolls: the dock may be short
    side->setMaximumWidth(280);

    auto* body = new QHBoxLayout;
    body->setContentsMargins(0, 0, 0, 0);
    body->addWidget(stack_, 1);
    body->addWidget(side);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(bar);
    layout->addLayout(body, 1);

    connect(filter_, &ParameterEditor::changed, this, [this] {
        if (syncing_ || run_ == model::kNoClusterRun || !filter_->isValid())
            return;
        const QString text = filter_->text();
        Q_EMIT filterEdited(run_, text == defaultFilterText() ? QString() : text);
    });
    connect(order_, &QComboBox::activated, this, [this] {
        if (run_ != model::kNoClusterRun)
            Q_EMIT orderRequested(run_, model::DiagramState::Order(order_->currentData().toInt()));
    });
    connect(alignToFirst_, &QCheckBox::clicked, this, &DiagramPanel::alignToFirstRequested);
    connect(connectedOnly_, &QCheckBox::clicked, this, [this](bool on) {
        if (run_ != model::kNoClusterRun)
            Q_EMIT connectedOnlyRequested(run_, on);
    });
    connect(stack_, &DiagramStack::trackMoved, this,
            [this](model::ClusterRunId run, std::uint32_t track, double centre) {
                if (run != model::kNoClusterRun)
                    Q_EMIT trackMoveRequested(run, track, centre);
            });
    connect(stack_, &DiagramStack::viewportChanged, this,
            [this](model::ClusterRunId run, const std::optional<model::DiagramViewport>& viewport) {
                if (!syncing_ && run != model::kNoClusterRun)
                    Q_EMIT viewportChanged(run, viewport);
            });
    connect(stack_, &DiagramStack::frameClicked, this, &DiagramPanel::frameRequested);
    connect(stack_, &DiagramStack::diagramPressed, this, [this](model::ClusterRunId run) {
        if (run != model::kNoClusterRun && run != run_)
            Q_EMIT runActivationRequested(run);
    });

    connect(&workbench_, &model::Workbench::activeClusterRunChanged, this, &DiagramPanel::sync);
    connect(&workbench_, &model::Workbench::clusterRunRemoved, this, &DiagramPanel::sync);
    connect(&workbench_, &model::Workbench::currentDataSetChanged, this, &DiagramPanel::sync);
    connect(&workbench_, &model::Workbench::comparisonChanged, this, &DiagramPanel::sync);
    connect(&workbench_, &model::Workbench::diagramStateChanged, this,
            [this](model::ClusterRunId run) {
                if (run == run_)
                    syncState();
                syncViewport(run);
            });
    connect(&workbench_, &model::Workbench::currentFrameChanged, stack_,
            &DiagramStack::setCurrentFrame);
    sync();
}

EvolutionDiagram& DiagramPanel::diagram() {
    EvolutionDiagram* active = stack_->diagramOf(run_);
    return active ? *active : stack_->diagramAt(0);
}

QToolButton* DiagramPanel::makeButton(const char* name, const QString& text, const QString& tip) {
    auto* button = new QToolButton(this);
    button->setObjectName(name);
    button->setText(text);
    button->setToolTip(tip);
    button->setToolButtonStyle(Qt::ToolButtonTextOnly);
    return button;
}

void DiagramPanel::sync() {
    const model::DiagramStackRuns shown = model::diagramStackRuns(workbench_);
    // The toolbar acts on the active run; while the stack leaves it out, on the top diagram's.
    model::ClusterRunId active = workbench_.activeClusterRun();
    if (shown.stacked() && std::ranges::find(shown.runs, active) == shown.runs.end())
        active = shown.runs.front();
    const auto run = workbench_.clusterRun(active);
    run_ = run ? active : model::kNoClusterRun;
    for (QWidget* control :
         std::initializer_list<QWidget*>{filter_, order_, connectedOnly_, reset_, export_})
        control->setEnabled(run != nullptr);

    std::vector<DiagramStack::Row> rows;
    for (std::size_t i = 0; i < shown.runs.size(); ++i) {
        const auto data = workbench_.clusterRun(shown.runs[i]);
        rows.push_back({shown.runs[i], QString::fromStdString(data->info().title), runColour(i)});
    }
    std::vector<model::ClusterRunId> before;
    for (std::size_t i = 0; i < stack_->size(); ++i)
        before.push_back(stack_->runAt(i));
    stack_->setRows(rows);
    stack_->setActiveRun(run_);
    alignToFirst_->setVisible(shown.stacked());
    alignToFirst_->setChecked(shown.alignedToFirst);
    for (std::size_t i = 0; i < stack_->size(); ++i) {
        EvolutionDiagram& diagram = stack_->diagramAt(i);
        if (stack_->runAt(i) == model::kNoClusterRun)
            diagram.setPlaceholderText(tr("Run a cluster criterion (Cluster criteria panel) to "
                                          "see how its clusters evolve."));
        else if (diagram.scene().lines().empty())
            diagram.setPlaceholderText(tr("Laying out the tracks…"));
        diagram.setCurrentFrame(workbench_.currentFrameIndex());
    }
    captionRun();
    for (std::size_t i = 0; i < stack_->size(); ++i)
        syncViewport(stack_->runAt(i));
    syncState();
    if (stack_->size() > 1)
        stack_->alignTimeTo(stack_->runAt(0));
    std::vector<model::ClusterRunId> after;
    for (std::size_t i = 0; i < stack_->size(); ++i)
        after.push_back(stack_->runAt(i));
    if (after != before)
        Q_EMIT diagramsChanged();
}

QString DiagramPanel::summaryOf(const EvolutionDiagramScene& scene) {
    return tr("%1 lines, %2 flow groups").arg(scene.lines().size()).arg(scene.bands().size());
}

void DiagramPanel::captionRun() {
    const auto data = workbench_.clusterRun(run_);
    if (!data) {
        caption_->setText(tr("No cluster run"));
        return;
    }
    const QString title = QString::fromStdString(data->info().title);
    const EvolutionDiagram* shown = stack_->diagramOf(run_);
    caption_->setText(shown && !shown->scene().lines().empty()
                          ? tr("%1 — %2").arg(title, summaryOf(shown->scene()))
                          : title);
}

void DiagramPanel::syncState() {
    const QScopedValueRollback guard(syncing_, true);
    const model::DiagramState state = workbench_.diagramState(run_);
    const QString text = QString::fromStdString(state.filter);
    if (filter_->text() != (text.isEmpty() ? defaultFilterText() : text))
        filter_->setText(text);
    order_->setCurrentIndex(order_->findData(int(state.order)));
    connectedOnly_->setChecked(state.selectedAndConnectedOnly);
    reset_->setEnabled(run_ != model::kNoClusterRun && !state.movedTracks.empty());
}

void DiagramPanel::syncViewport(model::ClusterRunId run) {
    if (EvolutionDiagram* diagram = stack_->diagramOf(run); diagram && run != model::kNoClusterRun)
        diagram->setViewport(workbench_.diagramState(run).viewport);
}

void DiagramPanel::setScene(model::ClusterRunId run,
                            std::shared_ptr<const EvolutionDiagramScene> scene) {
    EvolutionDiagram* diagram = stack_->diagramOf(run);
    if (!diagram || run == model::kNoClusterRun)
        return;
    if (!scene) {
        diagram->setPlaceholderText(tr("Laying out the tracks…"));
        return;
    }
    QString summary = summaryOf(*scene);
    const model::DiagramStackRuns shown = model::diagramStackRuns(workbench_);
    if (shown.stacked() && shown.alignedToFirst && run != shown.runs.front())
        if (const auto first = workbench_.clusterRun(shown.runs.front()))
            summary += tr(" · lined up with %1").arg(QString::fromStdString(first->info().title));
    diagram->setPlaceholderText(tr("No track passes the filter."));
    stack_->setScene(run, std::move(scene), summary);
    if (run == run_)
        captionRun();
    // A fitted diagram's frames may have grown with this scene: the others follow.
    stack_->alignTimeTo(stack_->runAt(0));
}

void DiagramPanel::showExportDialog(bool wholeDiagram) {
    auto* dialog = new QFileDialog(this, wholeDiagram ? tr("Export Whole Diagram")
                                                      : tr("Export Visible Part of the Diagram"));
    dialog->setObjectName("diagramExportDialog");
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setAcceptMode(QFileDialog::AcceptSave);
    const QStringList filters = {tr("SVG vector image (*.svg)"), tr("PDF document (*.pdf)"),
                                 tr("PNG image (*.png)")};
    dialog->setNameFilters(filters);
    dialog->setDefaultSuffix(QStringLiteral("svg"));
    connect(dialog, &QFileDialog::filterSelected, dialog, [dialog, filters](const QString& filter) {
        static const char* const suffixes[] = {"svg", "pdf", "png"};
        dialog->setDefaultSuffix(
            QLatin1String(suffixes[std::max<qsizetype>(0, filters.indexOf(filter))]));
    });
    connect(dialog, &QFileDialog::fileSelected, this,
            [this, wholeDiagram](const QString& path) { exportTo(path, wholeDiagram); });
    dialog->open();
}

void DiagramPanel::exportTo(const QString& path, bool wholeDiagram) {
    const auto format = DiagramExport::formatOf(path.toStdString());
    if (!format) {
        Q_EMIT exportFailed(tr("Cannot export the diagram to %1: the name must end in .svg, .pdf "
                               "or .png")
                                .arg(path));
        return;
    }
    const EvolutionDiagram& shown = diagram();
    const EvolutionDiagramScene& scene = shown.scene();
    DiagramExport::Request request;
    request.path = path.toStdString();
    request.format = *format;
    request.highlight = shown.highlight();
    request.currentFrame = shown.currentFrame();
    request.legend = legend_->isChecked();
    if (wholeDiagram) {
        // Room for every line: a few pixels each, within what viewers open.
        const double axis =
            DiagramDecorations::axisHeight(scene.timesteps()) + DiagramDecorations::kLegendHeight;
        request.size = QSize(std::max(shown.width(), 1600),
                             std::clamp(int(4 * scene.lines().size() + axis + 16),
                                        std::max(shown.height(), 600), 8000));
    } else {
        request.size = shown.size();
        request.viewport = shown.viewport();
    }
    request.pixelRatio = *format == DiagramExport::Format::Png ? 2.0 : 1.0;
    try {
        DiagramExport::write(scene, request);
        Q_EMIT exported(tr("Diagram exported to %1").arg(QFileInfo(path).absoluteFilePath()));
    } catch (const model::Error& error) {
        Q_EMIT exportFailed(QString::fromStdString(error.what()));
    }
}

} // namespace coalesce::views
