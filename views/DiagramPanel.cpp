#include "views/DiagramPanel.h"

#include "model/DiagramFilter.h"
#include "model/data/Error.h"
#include "views/DiagramDecorations.h"
#include "views/DiagramExport.h"
#include "views/ParameterEditor.h"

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
    : QWidget(parent), workbench_(workbench), diagram_(new EvolutionDiagram(this)),
      filter_(new ParameterEditor(this)), order_(new QComboBox(this)),
      connectedOnly_(new QCheckBox(tr("Connected only"), this)),
      reset_(makeButton("diagramResetMovesButton", tr("Reset Lines"),
                        tr("Put every line you moved back where the order puts it"))),
      export_(makeButton("diagramExportButton", tr("Export"),
                         tr("Save the diagram as SVG or PDF (vectors) or PNG"))),
      legend_(makeButton("diagramLegendButton", tr("Legend"),
                         tr("Show what thickness, colours, ends, dots and ticks mean"))),
      caption_(new QLabel(this)) {
    diagram_->setObjectName("evolutionDiagram");
    filter_->setObjectName("diagramFilter");
    filter_->setDeclarations(model::DiagramFilter::parameters(), kFilterOwner);
    order_->setObjectName("diagramOrderCombo");
    order_->addItem(tr("Layout"), int(model::DiagramState::Order::Layout));
    order_->addItem(tr("Track ID"), int(model::DiagramState::Order::Id));
    order_->setToolTip(tr("Line order: few crossings (Layout) or by track ID"));
    connectedOnly_->setObjectName("diagramConnectedOnly");
    connectedOnly_->setToolTip(tr("Selected and connected only: show only the selected tracks "
                                  "and those that exchange molecules with them"));
    caption_->setObjectName("diagramCaption");
    caption_->setTextInteractionFlags(Qt::TextSelectableByMouse);

    QToolButton* fit = makeButton("diagramFitButton", tr("Fit"), tr("Show the whole diagram (F)"));
    connect(fit, &QToolButton::clicked, diagram_, &EvolutionDiagram::fit);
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
    legend_->setChecked(diagram_->isLegendVisible());
    connect(legend_, &QToolButton::toggled, diagram_, &EvolutionDiagram::setLegendVisible);
    QToolButton* help = makeButton("diagramHelpButton", tr("?"), EvolutionDiagram::gestureHelp());
    connect(help, &QToolButton::clicked, help, [help] {
        QToolTip::showText(help->mapToGlobal(QPoint(0, help->height())), help->toolTip(), help);
    });
    diagram_->setToolTip(QString()); // items describe themselves on hover
    diagram_->setWhatsThis(EvolutionDiagram::gestureHelp());

    auto* bar = new QHBoxLayout;
    bar->setContentsMargins(0, 0, 0, 0);
    bar->addWidget(caption_, 1);
    bar->addWidget(new QLabel(tr("Order"), this));
    bar->addWidget(order_);
    bar->addWidget(connectedOnly_);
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
    body->addWidget(diagram_, 1);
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
    connect(connectedOnly_, &QCheckBox::clicked, this, [this](bool on) {
        if (run_ != model::kNoClusterRun)
            Q_EMIT connectedOnlyRequested(run_, on);
    });
    connect(diagram_, &EvolutionDiagram::trackMoved, this,
            [this](std::uint32_t track, double centre) {
                if (run_ != model::kNoClusterRun)
                    Q_EMIT trackMoveRequested(run_, track, centre);
            });
    connect(diagram_, &EvolutionDiagram::viewportChanged, this,
            [this](const std::optional<model::DiagramViewport>& viewport) {
                if (!syncing_ && run_ != model::kNoClusterRun)
                    Q_EMIT viewportChanged(run_, viewport);
            });
    connect(diagram_, &EvolutionDiagram::frameClicked, this, &DiagramPanel::frameRequested);

    connect(&workbench_, &model::Workbench::activeClusterRunChanged, this, &DiagramPanel::sync);
    connect(&workbench_, &model::Workbench::clusterRunRemoved, this, &DiagramPanel::sync);
    connect(&workbench_, &model::Workbench::diagramStateChanged, this,
            [this](model::ClusterRunId run) {
                if (run == run_)
                    syncState();
            });
    connect(&workbench_, &model::Workbench::currentFrameChanged, diagram_,
            &EvolutionDiagram::setCurrentFrame);
    sync();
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
    const model::ClusterRunId active = workbench_.activeClusterRun();
    const auto run = workbench_.clusterRun(active);
    const bool changed = active != run_;
    run_ = run ? active : model::kNoClusterRun;
    for (QWidget* control :
         std::initializer_list<QWidget*>{filter_, order_, connectedOnly_, reset_, export_})
        control->setEnabled(run != nullptr);
    if (!run) {
        caption_->setText(tr("No cluster run"));
        diagram_->setScene(nullptr);
        diagram_->setPlaceholderText(
            tr("Run a cluster criterion (Cluster criteria panel) to see how its clusters evolve."));
    } else if (changed) {
        caption_->setText(QString::fromStdString(run->info().title));
        diagram_->setScene(nullptr);
        diagram_->setPlaceholderText(tr("Laying out the tracks…"));
    }
    diagram_->setCurrentFrame(workbench_.currentFrameIndex());
    syncState();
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
    diagram_->setViewport(state.viewport);
}

void DiagramPanel::setScene(model::ClusterRunId run,
                            std::shared_ptr<const EvolutionDiagramScene> scene) {
    if (run != run_)
        return;
    if (!scene) {
        diagram_->setPlaceholderText(tr("Laying out the tracks…"));
        return;
    }
    const auto data = workbench_.clusterRun(run);
    caption_->setText(tr("%1 — %2 lines, %3 flow groups")
                          .arg(data ? QString::fromStdString(data->info().title) : QString())
                          .arg(scene->lines().size())
                          .arg(scene->bands().size()));
    diagram_->setPlaceholderText(tr("No track passes the filter."));
    diagram_->setScene(std::move(scene));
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
    const EvolutionDiagramScene& scene = diagram_->scene();
    DiagramExport::Request request;
    request.path = path.toStdString();
    request.format = *format;
    request.highlight = diagram_->highlight();
    request.currentFrame = diagram_->currentFrame();
    request.legend = diagram_->isLegendVisible();
    if (wholeDiagram) {
        // Room for every line: a few pixels each, within what viewers open.
        const double axis =
            DiagramDecorations::axisHeight(scene.timesteps()) + DiagramDecorations::kLegendHeight;
        request.size = QSize(std::max(diagram_->width(), 1600),
                             std::clamp(int(4 * scene.lines().size() + axis + 16),
                                        std::max(diagram_->height(), 600), 8000));
    } else {
        request.size = diagram_->size();
        request.viewport = diagram_->viewport();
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
