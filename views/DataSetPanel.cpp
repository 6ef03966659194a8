#include "views/DataSetPanel.h"

#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QPixmap>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <glm/glm.hpp>

namespace coalesce::views {
namespace {

constexpr QChar kThinSpace(0x2009);

// 4096 → "4 096" (thin spaces): large particle counts stay readable in any locale.
QString grouped(std::uint64_t value) {
    QString digits = QString::number(value);
    for (int i = digits.size() - 3; i > 0; i -= 3)
        digits.insert(i, kThinSpace);
    return digits;
}

QString number(double value) {
    return QString::number(value, 'g', 6);
}

QColor toQColor(const glm::vec3& c) {
    return QColor::fromRgbF(c.r, c.g, c.b);
}

QIcon swatch(const QColor& colour) {
    QPixmap pixmap(28, 14);
    pixmap.fill(colour);
    QPainter painter(&pixmap);
    painter.setPen(QColor(0, 0, 0, 110));
    painter.drawRect(pixmap.rect().adjusted(0, 0, -1, -1));
    return QIcon(pixmap);
}

QString periodicAxes(const model::Box& box) {
    QStringList axes;
    for (int axis = 0; axis < 3; ++axis)
        if (box.periodic(axis))
            axes << QString(QChar('x' + axis));
    return axes.isEmpty() ? DataSetPanel::tr("none") : axes.join(", ");
}

QString pointText(const glm::dvec3& p) {
    return QStringLiteral("(%1, %2, %3)").arg(number(p.x), number(p.y), number(p.z));
}

QString boxLengths(const model::Box& box) {
    const QString times = QStringLiteral(" × ");
    QString text = number(glm::length(box.cellVector(0))) + times +
                   number(glm::length(box.cellVector(1))) + times +
                   number(glm::length(box.cellVector(2)));
    if (box.isTriclinic())
        text += DataSetPanel::tr(" (triclinic)");
    return text;
}

// What the reader made of the file's columns, then the columns kept as they are.
QString quantitiesOf(const model::ParticleFrame& frame) {
    QStringList quantities{DataSetPanel::tr("ID"), DataSetPanel::tr("type"),
                           DataSetPanel::tr("position")};
    if (frame.hasVelocities())
        quantities << DataSetPanel::tr("velocity");
    if (frame.hasImageFlags())
        quantities << DataSetPanel::tr("image flags");
    if (frame.hasMoleculeIds())
        quantities << DataSetPanel::tr("molecule ID");
    for (const model::FloatColumn& column : frame.columns)
        quantities << QString::fromStdString(column.name);
    return quantities.join(", ");
}

} // namespace

DataSetPanel::DataSetPanel(model::Workbench& workbench, QWidget* parent)
    : QWidget(parent), workbench_(workbench), dataSets_(new QComboBox(this)),
      scroll_(new QScrollArea(this)), details_(new QWidget), emptyHint_(new QLabel(this)),
      types_(new QTableWidget(details_)) {
    dataSets_->setObjectName("dataSetCombo");
    dataSets_->setToolTip(tr("The data set the views show"));
    dataSets_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    dataSets_->setMinimumContentsLength(16);

    emptyHint_->setObjectName("dataSetEmptyHint");
    emptyHint_->setText(tr("No data set open.\n\nFile ▸ Open…, drop a trajectory on the window,"
                           "\nor name files on the command line."));
    emptyHint_->setAlignment(Qt::AlignCenter);
    emptyHint_->setWordWrap(true);
    emptyHint_->setEnabled(false); // drawn in the disabled (muted) text colour

    auto* summary = new QGroupBox(tr("Trajectory"), details_);
    auto* form = new QFormLayout(summary);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form->setLabelAlignment(Qt::AlignRight);
    file_ = addField(form, tr("File"), "fileValue");
    format_ = addField(form, tr("Format"), "formatValue");
    lengthUnit_ = addField(form, tr("Length unit"), "lengthUnitValue");
    frames_ = addField(form, tr("Frames"), "framesValue");
    particles_ = addField(form, tr("Particles"), "particlesValue");
    step_ = addField(form, tr("Step"), "stepValue");
    box_ = addField(form, tr("Box"), "boxValue");
    origin_ = addField(form, tr("Origin"), "originValue");
    periodic_ = addField(form, tr("Periodic"), "periodicValue");
    quantities_ = addField(form, tr("Per particle"), "quantitiesValue");
    quantities_->setWordWrap(true);

    auto* typesBox = new QGroupBox(tr("Particle types"), details_);
    types_->setObjectName("typesTable");
    types_->setColumnCount(TypeColumnCount);
    types_->setHorizontalHeaderLabels({tr("Type"), tr("Radius"), tr("Colour"), tr("Mass")});
    types_->verticalHeader()->setVisible(false);
    types_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    types_->horizontalHeader()->setSectionResizeMode(ColourColumn, QHeaderView::Stretch);
    types_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    types_->setSelectionMode(QAbstractItemView::NoSelection);
    types_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    types_->setAlternatingRowColors(true);
    types_->setToolTip(tr("Display radius and colour per type: edits apply to every view"));
    typeDefaultButtons_ = new QWidget(typesBox);
    auto* remember = new QPushButton(tr("Remember as defaults"), typeDefaultButtons_);
    remember->setObjectName("rememberTypeDefaultsButton");
    remember->setToolTip(tr("Use these radii, colours and masses for these type names in "
                            "every file opened from now on"));
    connect(remember, &QPushButton::clicked, this, &DataSetPanel::rememberTypesAsDefaults);
    auto* builtIn = new QPushButton(tr("Built-in defaults"), typeDefaultButtons_);
    builtIn->setObjectName("builtInTypeDefaultsButton");
    builtIn->setToolTip(tr("Forget what was remembered for these type names and go back to "
                           "the built-in element table"));
    connect(builtIn, &QPushButton::clicked, this, &DataSetPanel::restoreBuiltInTypeDefaults);
    auto* buttonsLayout = new QHBoxLayout(typeDefaultButtons_);
    buttonsLayout->setContentsMargins(0, 0, 0, 0);
    buttonsLayout->addWidget(remember);
    buttonsLayout->addWidget(builtIn);
    buttonsLayout->addStretch(1);
    typeDefaultButtons_->setVisible(workbench_.hasTypeDefaults());

    auto* typesLayout = new QVBoxLayout(typesBox);
    typesLayout->addWidget(types_);
    typesLayout->addWidget(typeDefaultButtons_);

    auto* detailsLayout = new QVBoxLayout(details_);
    detailsLayout->setContentsMargins(0, 0, 0, 0);
    detailsLayout->addWidget(summary);
    detailsLayout->addWidget(typesBox);
    detailsLayout->addStretch(1);

    // In a short dock the details scroll rather than squeeze.
    scroll_->setWidget(details_);
    scroll_->setWidgetResizable(true);
    scroll_->setFrameShape(QFrame::NoFrame);
    scroll_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    layout->addWidget(dataSets_);
    layout->addWidget(scroll_, 1);
    layout->addWidget(emptyHint_, 1);

    connect(dataSets_, &QComboBox::activated, this, [this](int row) {
        workbench_.setCurrentDataSet(dataSets_->itemData(row).value<model::DataSetId>());
    });
    connect(&workbench_, &model::Workbench::dataSetAdded, this, &DataSetPanel::syncDataSetList);
    connect(&workbench_, &model::Workbench::dataSetRemoved, this, &DataSetPanel::syncDataSetList);
    connect(&workbench_, &model::Workbench::currentDataSetChanged, this, [this] {
        syncDataSetList();
        syncSummary();
        syncTypes();
    });
    connect(&workbench_, &model::Workbench::currentFrameChanged, this,
            &DataSetPanel::syncFrameFields);
    connect(&workbench_, &model::Workbench::shownFrameChanged, this,
            &DataSetPanel::syncFrameFields);
    connect(&workbench_, &model::Workbench::particleTypesChanged, this,
            [this](model::DataSetId id) {
                if (id == workbench_.currentDataSetId())
                    syncTypes();
            });
    syncDataSetList();
    syncSummary();
    syncTypes();
}

QLabel* DataSetPanel::addField(QFormLayout* form, const QString& label, const QString& objectName) {
    auto* value = new QLabel(form->parentWidget());
    value->setObjectName(objectName);
    value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    form->addRow(label + ':', value);
    return value;
}

void DataSetPanel::syncDataSetList() {
    const QSignalBlocker blocker(dataSets_);
    dataSets_->clear();
    for (const model::DataSet* dataSet : workbench_.dataSets()) {
        dataSets_->addItem(QString::fromStdString(dataSet->displayName()),
                           QVariant::fromValue(dataSet->id()));
        dataSets_->setItemData(dataSets_->count() - 1,
                               QString::fromStdString(dataSet->trajectory().path), Qt::ToolTipRole);
        if (dataSet->id() == workbench_.currentDataSetId())
            dataSets_->setCurrentIndex(dataSets_->count() - 1);
    }
    const bool open = dataSets_->count() > 0;
    dataSets_->setVisible(open);
    scroll_->setVisible(open);
    emptyHint_->setVisible(!open);
}

void DataSetPanel::syncSummary() {
    const model::DataSet* current = workbench_.currentDataSet();
    if (current == nullptr)
        return;
    const model::Trajectory& trajectory = current->trajectory();
    const QString path = QString::fromStdString(trajectory.path);
    file_->setText(QString::fromStdString(current->displayName()));
    file_->setToolTip(path);
    format_->setText(QString::fromStdString(trajectory.format));
    const std::string_view unit = model::symbolOf(trajectory.lengthUnit());
    lengthUnit_->setText(QString::fromUtf8(unit.data(), static_cast<qsizetype>(unit.size())));
    lengthUnit_->setToolTip(tr("Positions, box and radii are in this unit"));
    const bool unitKnown = trajectory.lengthUnit() != model::LengthUnit::Unknown;
    types_->horizontalHeaderItem(RadiusColumn)
        ->setText(unitKnown ? tr("Radius (%1)").arg(lengthUnit_->text()) : tr("Radius"));
    frames_->setText(grouped(trajectory.frameCount()));
    syncFrameFields();
}

void DataSetPanel::syncFrameFields() {
    const model::DataSet* current = workbench_.currentDataSet();
    if (current == nullptr || current->frameCount() == 0)
        return;
    const std::size_t index = workbench_.currentFrameIndex();
    const model::FrameSource& source = *current->trajectory().frames;
    particles_->setText(grouped(source.particleCount(index)));
    step_->setText(QString::number(source.timestep(index)));

    // Quantities and box are the shown frame's: what the view draws, known without
    // loading anything.
    const auto frame = workbench_.shownFrame();
    const QString unknown = QStringLiteral("—");
    quantities_->setText(frame ? quantitiesOf(*frame) : unknown);
    const bool hasBox = frame && !frame->box.isEmpty();
    box_->setText(hasBox ? boxLengths(frame->box) : frame ? tr("none") : unknown);
    box_->setToolTip(hasBox ? tr("Cell vector lengths; volume %1").arg(number(frame->box.volume()))
                            : QString());
    origin_->setText(hasBox ? pointText(frame->box.origin()) : unknown);
    periodic_->setText(hasBox ? periodicAxes(frame->box) : unknown);
}

void DataSetPanel::syncTypes() {
    const model::DataSet* current = workbench_.currentDataSet();
    const std::vector<model::ParticleType> types =
        current ? current->types().all() : std::vector<model::ParticleType>{};

    bool sameNames = types_->rowCount() == static_cast<int>(types.size());
    for (int row = 0; sameNames && row < types_->rowCount(); ++row)
        sameNames =
            types_->item(row, NameColumn)->text() == QString::fromStdString(types[row].name);
    if (!sameNames) {
        types_->setRowCount(0);
        types_->setRowCount(static_cast<int>(types.size()));
        for (int row = 0; row < types_->rowCount(); ++row) {
            types_->setItem(row, NameColumn,
                            new QTableWidgetItem(QString::fromStdString(types[row].name)));
            auto* radius = new QDoubleSpinBox(types_);
            radius->setObjectName(QStringLiteral("radiusSpinBox%1").arg(row));
            radius->setRange(0.001, 1000.0);
            radius->setDecimals(3);
            radius->setSingleStep(0.05);
            radius->setKeyboardTracking(false);
            radius->setFrame(false);
            radius->setToolTip(tr("Display radius, in the trajectory's length unit"));
            connect(radius, &QDoubleSpinBox::valueChanged, this,
                    [this, row](double value) { editRadius(row, value); });
            types_->setCellWidget(row, RadiusColumn, radius);
            auto* colour = new QToolButton(types_);
            colour->setObjectName(QStringLiteral("colourButton%1").arg(row));
            colour->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
            colour->setAutoRaise(true);
            colour->setToolTip(tr("Choose the colour of this type"));
            connect(colour, &QToolButton::clicked, this, [this, row] { chooseColour(row); });
            types_->setCellWidget(row, ColourColumn, colour);
            types_->setItem(row, MassColumn, new QTableWidgetItem);
        }
    }
    for (int row = 0; row < types_->rowCount(); ++row) {
        const model::ParticleType& type = types[row];
        auto* radius = static_cast<QDoubleSpinBox*>(types_->cellWidget(row, RadiusColumn));
        const QSignalBlocker blocker(radius);
        radius->setValue(type.radius);
        auto* colour = static_cast<QToolButton*>(types_->cellWidget(row, ColourColumn));
        const QColor c = toQColor(type.colour);
        colour->setIcon(swatch(c));
        colour->setText(c.name());
        types_->item(row, MassColumn)->setText(number(type.mass));
    }
    fitTypesTableHeight();
}

void DataSetPanel::fitTypesTableHeight() {
    constexpr int kMaxVisibleRows = 12;
    int height = types_->horizontalHeader()->height() + 2 * types_->frameWidth();
    for (int row = 0; row < std::min(types_->rowCount(), kMaxVisibleRows); ++row)
        height += types_->rowHeight(row);
    if (types_->rowCount() == 0)
        height += types_->verticalHeader()->defaultSectionSize();
    types_->setFixedHeight(height);
}

void DataSetPanel::rememberTypesAsDefaults() {
    if (const model::DataSet* current = workbench_.currentDataSet())
        for (std::size_t i = 0; i < current->types().size(); ++i)
            workbench_.rememberTypeAsDefault(current->id(), i);
}

void DataSetPanel::restoreBuiltInTypeDefaults() {
    if (const model::DataSet* current = workbench_.currentDataSet())
        for (std::size_t i = 0; i < current->types().size(); ++i)
            workbench_.restoreBuiltInTypeDefault(current->id(), i);
}

void DataSetPanel::editRadius(int typeIndex, double radius) {
    const model::DataSet* current = workbench_.currentDataSet();
    if (current == nullptr || typeIndex >= static_cast<int>(current->types().size()))
        return;
    model::ParticleType type = current->types()[typeIndex];
    type.radius = radius;
    Q_EMIT particleTypeEdited(current->id(), static_cast<std::size_t>(typeIndex), type);
}

void DataSetPanel::chooseColour(int typeIndex) {
    const model::DataSet* current = workbench_.currentDataSet();
    if (current == nullptr || typeIndex >= static_cast<int>(current->types().size()))
        return;
    const model::ParticleType& type = current->types()[typeIndex];
    // open(), not exec(): no nested event loop, so frames keep arriving and playback goes
    // on while the user picks. The edit applies to the data set the dialog was opened for.
    auto* dialog = new QColorDialog(toQColor(type.colour), this);
    dialog->setObjectName("typeColourDialog");
    dialog->setWindowTitle(tr("Colour of type %1").arg(QString::fromStdString(type.name)));
    dialog->setOption(QColorDialog::DontUseNativeDialog);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QColorDialog::colorSelected, this,
            [this, id = current->id(), typeIndex](const QColor& chosen) {
                const model::DataSet* dataSet = workbench_.dataSet(id);
                if (dataSet == nullptr || typeIndex >= static_cast<int>(dataSet->types().size()))
                    return;
                model::ParticleType edited = dataSet->types()[typeIndex];
                edited.colour = {static_cast<float>(chosen.redF()),
                                 static_cast<float>(chosen.greenF()),
                                 static_cast<float>(chosen.blueF())};
                Q_EMIT particleTypeEdited(id, static_cast<std::size_t>(typeIndex), edited);
            });
    dialog->open();
}

} // namespace coalesce::views
