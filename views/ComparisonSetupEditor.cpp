#include "views/ComparisonSetupEditor.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QListWidget>
#include <QScopedValueRollback>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>

namespace coalesce::views {
namespace {

constexpr int kRunRole = Qt::UserRole;

QString nameOf(const model::ClusterRun& run) {
    return QString::fromStdString(run.info().name);
}

} // namespace

ComparisonSetupEditor::ComparisonSetupEditor(model::Workbench& workbench, QWidget* parent)
    : QWidget(parent), workbench_(workbench), list_(new QListWidget(this)),
      up_(new QToolButton(this)), down_(new QToolButton(this)),
      align_(new QCheckBox(tr("Align to first run"), this)) {
    list_->setObjectName("comparisonRunList");
    list_->setToolTip(tr("Checked runs are compared, top to bottom; the first is run A"));
    list_->setSelectionMode(QAbstractItemView::SingleSelection);
    // Titles are long ("geometric d=1.5 n≥4"): cut off, whole in the tooltip.
    list_->setTextElideMode(Qt::ElideRight);
    list_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    list_->setMinimumHeight(2 * list_->fontMetrics().height()); // a low dock stays low
    up_->setObjectName("comparisonRunUp");
    up_->setArrowType(Qt::UpArrow);
    up_->setToolTip(tr("Move the compared run up"));
    down_->setObjectName("comparisonRunDown");
    down_->setArrowType(Qt::DownArrow);
    down_->setToolTip(tr("Move the compared run down"));
    align_->setObjectName("comparisonAlignToFirst");
    align_->setToolTip(
        tr("Lay out every later run's diagram with the first run's line order as a constraint"));

    auto* buttons = new QVBoxLayout;
    buttons->addWidget(up_);
    buttons->addWidget(down_);
    buttons->addStretch(1);
    auto* row = new QHBoxLayout;
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(list_, 1);
    row->addLayout(buttons);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(row, 1);
    layout->addWidget(align_);

    connect(list_, &QListWidget::itemChanged, this, &ComparisonSetupEditor::onItemChanged);
    connect(list_, &QListWidget::currentRowChanged, this, &ComparisonSetupEditor::syncButtons);
    connect(up_, &QToolButton::clicked, this, [this] { moveCurrent(-1); });
    connect(down_, &QToolButton::clicked, this, [this] { moveCurrent(+1); });
    connect(align_, &QCheckBox::toggled, this, [this](bool on) {
        if (syncing_)
            return;
        model::ComparisonSetup setup = workbench_.comparison(workbench_.currentDataSetId());
        setup.alignToFirst = on;
        edit(std::move(setup), on ? tr("Align to First Run") : tr("Do Not Align to First Run"));
    });

    connect(&workbench_, &model::Workbench::comparisonChanged, this, &ComparisonSetupEditor::sync);
    connect(&workbench_, &model::Workbench::currentDataSetChanged, this,
            &ComparisonSetupEditor::sync);
    for (const auto signal :
         {&model::Workbench::clusterRunAdded, &model::Workbench::clusterRunRemoved})
        connect(&workbench_, signal, this, &ComparisonSetupEditor::sync);
    sync();
}

std::vector<model::ClusterRunId> ComparisonSetupEditor::listedRuns() const {
    std::vector<model::ClusterRunId> runs;
    for (int row = 0; row < list_->count(); ++row)
        runs.push_back(list_->item(row)->data(kRunRole).value<model::ClusterRunId>());
    return runs;
}

void ComparisonSetupEditor::sync() {
    const QScopedValueRollback guard(syncing_, true);
    const model::DataSetId dataSet = workbench_.currentDataSetId();
    const model::ComparisonSetup setup = workbench_.comparison(dataSet);
    std::vector<model::ClusterRunId> runs = setup.runs;
    for (const model::ClusterRunId run : workbench_.clusterRuns(dataSet))
        if (std::ranges::find(runs, run) == runs.end())
            runs.push_back(run);
    const model::ClusterRunId current =
        list_->currentItem() ? list_->currentItem()->data(kRunRole).value<model::ClusterRunId>()
                             : model::kNoClusterRun;
    list_->clear();
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const auto run = workbench_.clusterRun(runs[i]);
        const bool compared = i < setup.runs.size();
        // Compared runs are lettered as they stack, A at the top; the title on a second line.
        const QString place = compared ? QStringLiteral("%1 · ").arg(QChar('A' + int(i % 26))) : "";
        auto* item = new QListWidgetItem(place + nameOf(*run) + '\n' +
                                         QString::fromStdString(run->info().title));
        item->setData(kRunRole, QVariant::fromValue(runs[i]));
        item->setToolTip(QString::fromStdString(run->info().title + "\n" + run->info().spec()));
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable);
        item->setCheckState(compared ? Qt::Checked : Qt::Unchecked);
        list_->addItem(item);
        if (runs[i] == current)
            list_->setCurrentItem(item);
    }
    align_->setChecked(setup.alignToFirst);
    align_->setEnabled(setup.compares());
    syncButtons();
}

void ComparisonSetupEditor::syncButtons() {
    const int row = list_->currentRow();
    const int compared = int(workbench_.comparison(workbench_.currentDataSetId()).runs.size());
    up_->setEnabled(row > 0 && row < compared);
    down_->setEnabled(row >= 0 && row + 1 < compared);
}

void ComparisonSetupEditor::onItemChanged() {
    if (syncing_)
        return;
    model::ComparisonSetup setup = workbench_.comparison(workbench_.currentDataSetId());
    // The checked rows in the list's order: a newly checked run joins at the bottom.
    std::vector<model::ClusterRunId> checked;
    QString changed;
    bool added = false;
    for (int row = 0; row < list_->count(); ++row) {
        const QListWidgetItem* item = list_->item(row);
        const auto run = item->data(kRunRole).value<model::ClusterRunId>();
        const bool wasCompared = std::ranges::find(setup.runs, run) != setup.runs.end();
        if (item->checkState() == Qt::Checked)
            checked.push_back(run);
        if (wasCompared != (item->checkState() == Qt::Checked)) {
            changed = nameOf(*workbench_.clusterRun(run));
            added = !wasCompared;
        }
    }
    setup.runs = std::move(checked);
    edit(std::move(setup),
         added ? tr("Compare Run %1").arg(changed) : tr("Stop Comparing Run %1").arg(changed));
}

void ComparisonSetupEditor::moveCurrent(int delta) {
    model::ComparisonSetup setup = workbench_.comparison(workbench_.currentDataSetId());
    const int row = list_->currentRow();
    const int to = row + delta;
    if (row < 0 || to < 0 || row >= int(setup.runs.size()) || to >= int(setup.runs.size()))
        return;
    const QString name = nameOf(*workbench_.clusterRun(setup.runs[std::size_t(row)]));
    std::swap(setup.runs[std::size_t(row)], setup.runs[std::size_t(to)]);
    edit(std::move(setup),
         delta < 0 ? tr("Move Run %1 Up").arg(name) : tr("Move Run %1 Down").arg(name));
}

void ComparisonSetupEditor::edit(model::ComparisonSetup setup, const QString& text) {
    Q_EMIT setupEdited(workbench_.currentDataSetId(), setup, text);
    // Until the window applies the edit (or refuses it), the list shows what is.
    sync();
}

} // namespace coalesce::views
