#include "views/DiagramStack.h"

#include "views/DiagramStyle.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPixmap>
#include <QVBoxLayout>
#include <algorithm>
#include <limits>

namespace coalesce::views {
namespace {

constexpr int kSwatchPixels = 12;

QPixmap swatchOf(const QColor& colour) {
    QPixmap pixmap(kSwatchPixels, kSwatchPixels);
    pixmap.fill(colour.isValid() ? colour : DiagramStyle::kAxis);
    return pixmap;
}

} // namespace

DiagramStack::DiagramStack(QWidget* parent) : QWidget(parent), layout_(new QVBoxLayout(this)) {
    layout_->setContentsMargins(0, 0, 0, 0);
    layout_->setSpacing(2);
    setRows({Row{}});
}

DiagramStack::Shown DiagramStack::makeRow() {
    Shown row;
    row.title = new QWidget(this);
    row.title->setObjectName("diagramStackTitle");
    auto* bar = new QHBoxLayout(row.title);
    bar->setContentsMargins(8, 2, 8, 0);
    bar->setSpacing(6);
    row.swatch = new QLabel(row.title);
    row.name = new QLabel(row.title);
    row.summary = new QLabel(row.title);
    QPalette muted = row.summary->palette();
    muted.setColor(QPalette::WindowText, DiagramStyle::kAxis);
    row.summary->setPalette(muted);
    bar->addWidget(row.swatch);
    bar->addWidget(row.name);
    bar->addWidget(row.summary, 1);
    row.diagram = new EvolutionDiagram(this);
    row.diagram->setObjectName("evolutionDiagram");
    row.diagram->installEventFilter(this);
    EvolutionDiagram* diagram = row.diagram;
    connect(diagram, &EvolutionDiagram::viewportChanged, this,
            [this, diagram](const std::optional<model::DiagramViewport>& viewport) {
                if (const auto i = indexOf(diagram)) {
                    Q_EMIT viewportChanged(rows_[*i].run, viewport);
                    followTime(*i, viewport);
                }
            });
    connect(diagram, &EvolutionDiagram::frameClicked, this, &DiagramStack::frameClicked);
    connect(diagram, &EvolutionDiagram::trackMoved, this,
            [this, diagram](std::uint32_t track, double centre) {
                if (const auto i = indexOf(diagram))
                    Q_EMIT trackMoved(rows_[*i].run, track, centre);
            });
    return row;
}

void DiagramStack::setRows(const std::vector<Row>& rows) {
    const std::vector<Row> wanted = rows.empty() ? std::vector<Row>{Row{}} : rows;
    // Diagrams beyond the rows wanted go; new ones come below.
    while (rows_.size() > wanted.size()) {
        delete rows_.back().title;
        delete rows_.back().diagram;
        rows_.pop_back();
    }
    while (rows_.size() < wanted.size()) {
        rows_.push_back(makeRow());
        layout_->addWidget(rows_.back().title);
        layout_->addWidget(rows_.back().diagram, 1);
    }
    const bool stacked = wanted.size() > 1;
    for (std::size_t i = 0; i < wanted.size(); ++i) {
        Shown& row = rows_[i];
        if (row.run != wanted[i].run) {
            row.diagram->setScene(nullptr);
            row.summary->clear();
        }
        row.run = wanted[i].run;
        row.swatch->setPixmap(swatchOf(wanted[i].colour));
        row.name->setText(wanted[i].title);
        row.title->setVisible(stacked);
        const bool bottom = i + 1 == wanted.size();
        row.diagram->setTimeAxisVisible(bottom);
        row.diagram->setLegendVisible(bottom && legend_);
    }
    setActiveRun(active_);
    shareFittedFrames();
}

EvolutionDiagram* DiagramStack::diagramOf(model::ClusterRunId run) const {
    const auto row = std::ranges::find(rows_, run, &Shown::run);
    return row == rows_.end() ? nullptr : row->diagram;
}

std::optional<std::size_t> DiagramStack::indexOf(const QObject* diagram) const {
    const auto row = std::ranges::find(rows_, diagram,
                                       [](const Shown& r) -> const QObject* { return r.diagram; });
    return row == rows_.end() ? std::nullopt : std::optional(std::size_t(row - rows_.begin()));
}

void DiagramStack::setScene(model::ClusterRunId run,
                            std::shared_ptr<const EvolutionDiagramScene> scene,
                            const QString& summary) {
    const auto row = std::ranges::find(rows_, run, &Shown::run);
    if (row == rows_.end())
        return;
    row->summary->setText(summary);
    row->diagram->setScene(std::move(scene));
    shareFittedFrames();
}

void DiagramStack::setActiveRun(model::ClusterRunId run) {
    active_ = run;
    for (Shown& row : rows_) {
        QFont font = row.name->font();
        font.setBold(row.run == run);
        row.name->setFont(font);
    }
}

void DiagramStack::setCurrentFrame(std::size_t frame) {
    for (const Shown& row : rows_)
        row.diagram->setCurrentFrame(frame);
}

void DiagramStack::setLegendVisible(bool visible) {
    legend_ = visible;
    rows_.back().diagram->setLegendVisible(visible);
}

void DiagramStack::fit() {
    for (const Shown& row : rows_)
        row.diagram->fit();
}

void DiagramStack::alignTimeTo(model::ClusterRunId run) {
    const auto row = std::ranges::find(rows_, run, &Shown::run);
    if (row == rows_.end())
        return;
    const EvolutionDiagram& source = *row->diagram;
    followTime(std::size_t(row - rows_.begin()),
               source.isFitted() ? std::nullopt : std::optional(source.viewport()));
}

void DiagramStack::followTime(std::size_t source,
                              const std::optional<model::DiagramViewport>& viewport) {
    for (std::size_t i = 0; i < rows_.size(); ++i) {
        if (i == source)
            continue;
        EvolutionDiagram& diagram = *rows_[i].diagram;
        std::optional<model::DiagramViewport> follow;
        if (viewport) {
            // The same frames; the tracks as this diagram shows them.
            model::DiagramViewport own = diagram.viewport();
            own.firstFrame = viewport->firstFrame;
            own.lastFrame = viewport->lastFrame;
            follow = own;
        }
        if (follow == (diagram.isFitted() ? std::nullopt : std::optional(diagram.viewport())))
            continue;
        diagram.setViewport(follow);
        Q_EMIT viewportChanged(rows_[i].run, follow);
    }
}

void DiagramStack::shareFittedFrames() {
    double first = std::numeric_limits<double>::infinity();
    double last = -first;
    for (const Shown& row : rows_) {
        const QRectF bounds = row.diagram->scene().bounds();
        if (bounds.isEmpty())
            continue;
        first = std::min(first, bounds.left());
        last = std::max(last, bounds.right());
    }
    const bool shared = rows_.size() > 1 && first < last;
    for (const Shown& row : rows_)
        row.diagram->setFittedFrames(shared ? std::optional(std::pair(first, last)) : std::nullopt);
}

bool DiagramStack::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::MouseButtonPress)
        if (const auto i = indexOf(watched))
            Q_EMIT diagramPressed(rows_[*i].run);
    return QWidget::eventFilter(watched, event);
}

} // namespace coalesce::views
