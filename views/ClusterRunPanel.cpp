#include "views/ClusterRunPanel.h"

#include "model/RunSpec.h"
#include "model/data/Error.h"
#include "views/ParameterEditor.h"
#include "views/SweepDialog.h"

#include <QAction>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <optional>

namespace coalesce::views {
namespace {

constexpr int kRunIdRole = Qt::UserRole;

QString toQt(const std::string& text) {
    return QString::fromStdString(text);
}

} // namespace

ClusterRunPanel::ClusterRunPanel(model::Workbench& workbench, QWidget* parent)
    : QWidget(parent), workbench_(workbench), emptyHint_(new QLabel(this)),
      content_(new QWidget(this)), criterion_(new QComboBox), parameters_(new ParameterEditor),
      runParameters_(new ParameterEditor), name_(new QLineEdit), preview_(new QLineEdit),
      title_(new QLabel), message_(new QLabel), addButton_(new QPushButton(tr("Add to Queue"))),
      runButton_(new QPushButton(tr("Run"))), sweepButton_(new QPushButton(tr("Sweep…"))),
      queueList_(new QListWidget), removeQueuedButton_(new QPushButton(tr("Remove"))),
      runs_(new QTreeWidget), removeRunButton_(new QPushButton(tr("Remove"))),
      editCopyButton_(new QPushButton(tr("Edit Copy"))) {
    emptyHint_->setObjectName("clusterRunEmptyHint");
    emptyHint_->setText(
        tr("No data set open.\n\nOpen a trajectory to run cluster criteria on it."));
    emptyHint_->setAlignment(Qt::AlignCenter);
    emptyHint_->setWordWrap(true);
    emptyHint_->setEnabled(false); // drawn in the muted text colour

    criterion_->setObjectName("criterionCombo");
    criterion_->setToolTip(tr("What counts as a cluster"));
    parameters_->setObjectName("criterionParameters");
    runParameters_->setObjectName("runParameters");
    name_->setObjectName("runNameEdit");
    name_->setToolTip(tr("The run's name: unique per data set, and the folder the command line "
                         "writes its results to. Empty: the default shown."));
    preview_->setObjectName("specPreview");
    preview_->setReadOnly(true);
    preview_->setToolTip(tr("The same run on the command line: coalesce cluster --criterion "
                            "SPEC (select and copy it)"));
    title_->setObjectName("runTitleLabel");
    title_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    message_->setObjectName("runPanelMessage");
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    message_->setStyleSheet("color: #d32f2f;");
    message_->hide();
    addButton_->setObjectName("addToQueueButton");
    addButton_->setToolTip(tr("Keep this run in the queue and set up another one"));
    runButton_->setObjectName("runButton");
    runButton_->setDefault(true);
    sweepButton_->setObjectName("sweepButton");
    sweepButton_->setToolTip(tr("Compute this run over a range of one or two of its parameters, "
                                "as one background job, and compare the runs"));
    auto* defaults = new QPushButton(tr("Defaults"));
    defaults->setObjectName("defaultsButton");
    defaults->setToolTip(tr("Every parameter back to its default"));

    auto* newRun = new QGroupBox(tr("New run"));
    auto* form = new QFormLayout(newRun);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form->addRow(tr("Criterion"), criterion_);
    form->addRow(parameters_);
    form->addRow(runParameters_);
    form->addRow(tr("Name"), name_);
    form->addRow(tr("Spec"), preview_);
    form->addRow(tr("Title"), title_);
    form->addRow(message_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(defaults);
    buttons->addStretch(1);
    buttons->addWidget(sweepButton_);
    buttons->addWidget(addButton_);
    buttons->addWidget(runButton_);
    form->addRow(buttons);

    queueList_->setObjectName("runQueueList");
    queueList_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    queueList_->setMaximumHeight(queueList_->fontMetrics().height() * 6);
    removeQueuedButton_->setObjectName("removeQueuedButton");
    auto* queueBox = new QGroupBox(tr("Queue"));
    auto* queueLayout = new QVBoxLayout(queueBox);
    queueLayout->addWidget(queueList_);
    auto* queueButtons = new QHBoxLayout;
    queueButtons->addStretch(1);
    queueButtons->addWidget(removeQueuedButton_);
    queueLayout->addLayout(queueButtons);

    runs_->setObjectName("clusterRunList");
    runs_->setColumnCount(2);
    runs_->setHeaderLabels({tr("Run"), tr("Name")});
    runs_->setRootIsDecorated(false);
    runs_->setUniformRowHeights(true);
    runs_->header()->setStretchLastSection(false);
    runs_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    runs_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    runs_->setContextMenuPolicy(Qt::ActionsContextMenu);
    auto* editAction = new QAction(tr("Edit Copy"), runs_);
    auto* removeAction = new QAction(tr("Remove"), runs_);
    removeAction->setShortcut(QKeySequence::Delete);
    removeAction->setShortcutContext(Qt::WidgetShortcut);
    // Where runs are listed, they can join the comparison (the Comparison dock's set-up).
    auto* compareAction = new QAction(tr("Add to Comparison"), runs_);
    compareAction->setObjectName("addToComparisonAction");
    runs_->addActions({editAction, compareAction, removeAction});
    removeRunButton_->setObjectName("removeRunButton");
    removeRunButton_->setToolTip(tr("Drop the selected run's results"));
    editCopyButton_->setObjectName("editCopyButton");
    editCopyButton_->setToolTip(tr("Load the selected run's parameters into the editor"));
    auto* runsBox = new QGroupBox(tr("Runs of this data set"));
    auto* runsLayout = new QVBoxLayout(runsBox);
    runsLayout->addWidget(runs_, 1);
    auto* runButtons = new QHBoxLayout;
    runButtons->addStretch(1);
    runButtons->addWidget(editCopyButton_);
    runButtons->addWidget(removeRunButton_);
    runsLayout->addLayout(runButtons);

    auto* contentLayout = new QVBoxLayout(content_);
    contentLayout->setContentsMargins(0, 0, 0, 0);
    contentLayout->addWidget(newRun);
    contentLayout->addWidget(queueBox);
    contentLayout->addWidget(runsBox, 1);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(emptyHint_);
    layout->addWidget(content_, 1);

    connect(criterion_, &QComboBox::currentIndexChanged, this, &ClusterRunPanel::chooseCriterion);
    connect(parameters_, &ParameterEditor::changed, this, &ClusterRunPanel::syncPreview);
    connect(runParameters_, &ParameterEditor::changed, this, &ClusterRunPanel::syncPreview);
    connect(name_, &QLineEdit::textChanged, this, &ClusterRunPanel::syncPreview);
    connect(defaults, &QPushButton::clicked, this, [this] {
        parameters_->resetToDefaults();
        runParameters_->resetToDefaults();
        name_->clear();
    });
    connect(addButton_, &QPushButton::clicked, this, &ClusterRunPanel::addToQueue);
    connect(runButton_, &QPushButton::clicked, this, &ClusterRunPanel::run);
    connect(sweepButton_, &QPushButton::clicked, this, &ClusterRunPanel::sweep);
    connect(removeQueuedButton_, &QPushButton::clicked, this, &ClusterRunPanel::removeFromQueue);
    connect(queueList_, &QListWidget::itemSelectionChanged, this,
            [this] { removeQueuedButton_->setEnabled(!queueList_->selectedItems().isEmpty()); });
    connect(runs_, &QTreeWidget::itemSelectionChanged, this, [this] {
        const model::ClusterRunId run = selectedRun();
        removeRunButton_->setEnabled(run != model::kNoClusterRun);
        editCopyButton_->setEnabled(run != model::kNoClusterRun);
        if (run != model::kNoClusterRun)
            Q_EMIT activeRunRequested(run);
    });
    connect(runs_, &QTreeWidget::itemDoubleClicked, this, &ClusterRunPanel::editCopyOfSelectedRun);
    connect(editAction, &QAction::triggered, this, &ClusterRunPanel::editCopyOfSelectedRun);
    connect(removeAction, &QAction::triggered, this, &ClusterRunPanel::removeSelectedRun);
    connect(compareAction, &QAction::triggered, this, [this] {
        if (const model::ClusterRunId run = selectedRun(); run != model::kNoClusterRun)
            Q_EMIT comparisonRequested(run);
    });
    connect(editCopyButton_, &QPushButton::clicked, this, &ClusterRunPanel::editCopyOfSelectedRun);
    connect(removeRunButton_, &QPushButton::clicked, this, &ClusterRunPanel::removeSelectedRun);

    connect(&workbench_, &model::Workbench::currentDataSetChanged, this,
            &ClusterRunPanel::syncDataSet);
    const auto runsChanged = [this](model::DataSetId dataSet) {
        if (dataSet != workbench_.currentDataSetId())
            return;
        syncRunList();
        syncName();
        syncPreview();
    };
    connect(&workbench_, &model::Workbench::clusterRunAdded, this, runsChanged);
    connect(&workbench_, &model::Workbench::clusterRunRemoved, this, runsChanged);
    connect(&workbench_, &model::Workbench::activeClusterRunChanged, this,
            &ClusterRunPanel::syncActiveRun);

    removeQueuedButton_->setEnabled(false);
    syncDataSet();
}

void ClusterRunPanel::setCriteria(std::vector<Criterion> criteria,
                                  std::vector<model::ParameterDescriptor> runParameters,
                                  SpecChecker check) {
    criteria_ = std::move(criteria);
    check_ = std::move(check);
    editedParameters_.clear();
    shownCriterion_ = -1;
    runParameters_->setDeclarations(std::move(runParameters), tr("run"));
    {
        const QSignalBlocker blocker(criterion_);
        criterion_->clear();
        for (const Criterion& c : criteria_) {
            criterion_->addItem(c.title, c.kind);
            criterion_->setItemData(criterion_->count() - 1, c.kind, Qt::ToolTipRole);
        }
    }
    chooseCriterion(criterion_->currentIndex());
}

void ClusterRunPanel::chooseCriterion(int index) {
    if (shownCriterion_ >= 0 && parameters_->isValid())
        editedParameters_[criteria_[shownCriterion_].kind] = parameters_->text();
    shownCriterion_ = index;
    if (index < 0 || index >= static_cast<int>(criteria_.size())) {
        parameters_->setDeclarations({}, {});
    } else {
        const Criterion& c = criteria_[index];
        parameters_->setDeclarations(c.parameters, c.kind);
        // Coming back to a criterion finds it as the user left it.
        if (const auto it = editedParameters_.constFind(c.kind); it != editedParameters_.cend())
            parameters_->setText(*it);
    }
    syncName();
    syncPreview();
}

QString ClusterRunPanel::name() const {
    const QString typed = name_->text().trimmed();
    return typed.isEmpty() ? name_->placeholderText() : typed;
}

QString ClusterRunPanel::spec() const {
    if (shownCriterion_ < 0)
        return {};
    // The editors write each of their own keys once, and no criterion declares a run-level
    // key: the items cannot clash.
    model::RunSpec spec(criteria_[shownCriterion_].kind.toStdString(),
                        parameters_->text().toStdString());
    spec.append(runParameters_->text().toStdString());
    spec.set("name", name().toStdString());
    return toQt(spec.text());
}

QString ClusterRunPanel::loadSpec(const QString& text) {
    std::optional<model::RunSpec> spec;
    try {
        spec = model::RunSpec::parse(text.toStdString());
    } catch (const model::Error& error) {
        return toQt(error.message());
    }
    const int index = criterion_->findData(toQt(spec->kind()));
    if (index < 0)
        return tr("no criterion '%1' is offered here").arg(toQt(spec->kind()));
    const QString name = toQt(spec->take("name").value_or(std::string()));
    model::RunSpec run(spec->kind());
    for (const model::ParameterDescriptor& d : runParameters_->declarations())
        if (std::optional<std::string> value = spec->take(d.key))
            run.set(d.key, std::move(*value));
    criterion_->setCurrentIndex(index);
    if (QString error = parameters_->setText(toQt(spec->itemText())); !error.isEmpty())
        return error;
    if (QString error = runParameters_->setText(toQt(run.itemText())); !error.isEmpty())
        return error;
    name_->setText(name.isEmpty() ? QString() : uniqueName(name));
    return {};
}

QStringList ClusterRunPanel::queue() const {
    QStringList specs;
    for (const Queued& q : queue_)
        specs << q.spec;
    return specs;
}

void ClusterRunPanel::setPendingNames(model::DataSetId dataSet, const QStringList& names) {
    if (names.isEmpty())
        pendingNames_.remove(dataSet);
    else
        pendingNames_.insert(dataSet, names);
    if (dataSet != workbench_.currentDataSetId())
        return;
    syncName();
    syncPreview();
}

std::vector<std::string> ClusterRunPanel::unfinishedNames() const {
    std::vector<std::string> names;
    for (const QString& name : pendingNames_.value(workbench_.currentDataSetId()))
        names.push_back(name.toStdString());
    for (const Queued& q : queue_)
        names.push_back(q.name.toStdString());
    return names;
}

QString ClusterRunPanel::uniqueName(const QString& base) const {
    return toQt(workbench_.freeClusterRunName(workbench_.currentDataSetId(), base.toStdString(),
                                              unfinishedNames()));
}

void ClusterRunPanel::syncName() {
    name_->setPlaceholderText(shownCriterion_ < 0 ? QString()
                                                  : uniqueName(criteria_[shownCriterion_].kind));
}

void ClusterRunPanel::syncPreview() {
    QString error;
    SpecCheck check;
    const QString spec = this->spec();
    if (shownCriterion_ < 0)
        error = tr("No criterion to choose from.");
    else if (!parameters_->isValid())
        error = parameters_->errorText();
    else if (!runParameters_->isValid())
        error = runParameters_->errorText();
    else if (uniqueName(name()) != name())
        error = tr("A run named '%1' exists, is being computed or is queued; choose another name.")
                    .arg(name());
    else if (check_) {
        check = check_(spec);
        error = check.error;
    }
    const bool valid = error.isEmpty();
    preview_->setText(valid ? spec : QString());
    preview_->setCursorPosition(0); // the kind and the first parameters, not the name
    title_->setText(valid ? check.title : QString());
    // The editors show their own errors beside the fields; the panel adds the rest.
    const bool ownError = parameters_->isValid() && runParameters_->isValid();
    message_->setText(ownError ? error : QString());
    message_->setVisible(ownError && !valid);

    const bool open = workbench_.currentDataSet() != nullptr;
    addButton_->setEnabled(open && valid);
    sweepButton_->setEnabled(open && valid);
    const bool queued = !queue_.empty();
    runButton_->setEnabled(open && (queued || valid));
    runButton_->setText(queued ? tr("Run %n Queued", nullptr, static_cast<int>(queue_.size()))
                               : tr("Run"));
    runButton_->setToolTip(queued  ? tr("Compute the queued runs as one background job")
                           : valid ? tr("Compute this run as a background job")
                                   : error);
}

void ClusterRunPanel::syncDataSet() {
    const bool open = workbench_.currentDataSet() != nullptr;
    emptyHint_->setVisible(!open);
    content_->setEnabled(open);
    syncRunList();
    syncName();
    syncPreview();
}

void ClusterRunPanel::syncRunList() {
    const QSignalBlocker blocker(runs_);
    runs_->clear();
    for (const model::ClusterRunId id : workbench_.clusterRuns(workbench_.currentDataSetId())) {
        const auto run = workbench_.clusterRun(id);
        if (!run)
            continue;
        auto* item = new QTreeWidgetItem(runs_, {toQt(run->info().title), toQt(run->info().name)});
        item->setData(0, kRunIdRole, QVariant::fromValue<qulonglong>(id));
        const QString tip = tr("%1\n%2 frames; double-click to edit a copy")
                                .arg(toQt(run->info().spec()))
                                .arg(run->frameCount());
        item->setToolTip(0, tip);
        item->setToolTip(1, tip);
    }
    syncActiveRun();
}

void ClusterRunPanel::syncActiveRun() {
    const QSignalBlocker blocker(runs_);
    runs_->clearSelection();
    const model::ClusterRunId active = workbench_.activeClusterRun();
    for (int i = 0; i < runs_->topLevelItemCount(); ++i) {
        QTreeWidgetItem* item = runs_->topLevelItem(i);
        if (item->data(0, kRunIdRole).toULongLong() == active) {
            item->setSelected(true);
            runs_->setCurrentItem(item);
        }
    }
    const bool selected = selectedRun() != model::kNoClusterRun;
    removeRunButton_->setEnabled(selected);
    editCopyButton_->setEnabled(selected);
}

model::ClusterRunId ClusterRunPanel::selectedRun() const {
    const QList<QTreeWidgetItem*> selected = runs_->selectedItems();
    return selected.isEmpty() ? model::kNoClusterRun
                              : selected.front()->data(0, kRunIdRole).toULongLong();
}

void ClusterRunPanel::addToQueue() {
    if (!addButton_->isEnabled())
        return;
    queue_.push_back({spec(), name()});
    auto* item = new QListWidgetItem(tr("%1 — %2").arg(title_->text(), name()), queueList_);
    item->setToolTip(queue_.back().spec);
    name_->clear(); // the typed name is used up; the next run gets the next default
    syncName();
    syncPreview();
}

void ClusterRunPanel::removeFromQueue() {
    for (int row = queueList_->count() - 1; row >= 0; --row)
        if (queueList_->item(row)->isSelected()) {
            delete queueList_->takeItem(row);
            queue_.erase(queue_.begin() + row);
        }
    syncName();
    syncPreview();
}

void ClusterRunPanel::run() {
    if (!runButton_->isEnabled())
        return;
    const QStringList specs = queue_.empty() ? QStringList{spec()} : queue();
    queue_.clear();
    queueList_->clear();
    name_->clear();
    syncName();
    syncPreview();
    Q_EMIT runsRequested(workbench_.currentDataSetId(), specs);
}

void ClusterRunPanel::sweep() {
    if (!sweepButton_->isEnabled())
        return;
    const auto error = [check = check_](const QString& spec) {
        return check ? check(spec).error : QString();
    };
    auto* dialog = new SweepDialog(model::RunSpec::parse(spec().toStdString()),
                                   criteria_[shownCriterion_].parameters, error, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    const model::DataSetId dataSet = workbench_.currentDataSetId();
    connect(dialog, &QDialog::accepted, this, [this, dialog, dataSet] {
        if (const QString spec = dialog->spec();
            !spec.isEmpty() && workbench_.dataSet(dataSet) != nullptr)
            Q_EMIT runsRequested(dataSet, {spec});
    });
    dialog->open();
}

void ClusterRunPanel::removeSelectedRun() {
    if (const model::ClusterRunId run = selectedRun(); run != model::kNoClusterRun)
        Q_EMIT runRemovalRequested(run);
}

void ClusterRunPanel::editCopyOfSelectedRun() {
    const auto run = workbench_.clusterRun(selectedRun());
    if (!run)
        return;
    if (const QString error = loadSpec(toQt(run->info().spec())); !error.isEmpty()) {
        message_->setText(error);
        message_->show();
    }
}

} // namespace coalesce::views
