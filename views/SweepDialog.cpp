#include "views/SweepDialog.h"

#include "model/RunSpecSweep.h"
#include "model/data/Error.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <algorithm>

namespace coalesce::views {
namespace {

QString toQt(const std::string& text) {
    return QString::fromStdString(text);
}

bool numeric(const model::ParameterDescriptor& d) {
    return d.type == model::ParameterType::Double || d.type == model::ParameterType::Int;
}

} // namespace

SweepDialog::SweepDialog(model::RunSpec run,
                         const std::vector<model::ParameterDescriptor>& parameters, SpecError check,
                         QWidget* parent)
    : QDialog(parent), run_(std::move(run)), check_(std::move(check)), preview_(new QLabel),
      message_(new QLabel),
      buttons_(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel)) {
    setObjectName("sweepDialog");
    setWindowTitle(tr("Sweep %1").arg(toQt(run_.kind())));
    std::copy_if(parameters.begin(), parameters.end(), std::back_inserter(parameters_), numeric);

    auto* grid = new QGridLayout;
    grid->addWidget(new QLabel(tr("Parameter")), 0, 0);
    grid->addWidget(new QLabel(tr("From")), 0, 1);
    grid->addWidget(new QLabel(tr("To")), 0, 2);
    grid->addWidget(new QLabel(tr("Step")), 0, 3);
    for (int a = 0; a < 2; ++a) {
        Axis& axis = axes_[a];
        axis = {new QComboBox, new QLineEdit, new QLineEdit, new QLineEdit};
        const QString n = QString::number(a + 1);
        axis.parameter->setObjectName("sweepParameter" + n);
        axis.from->setObjectName("sweepFrom" + n);
        axis.to->setObjectName("sweepTo" + n);
        axis.step->setObjectName("sweepStep" + n);
        axis.step->setToolTip(tr("Whole-number parameters may leave it empty: step 1"));
        if (a == 1)
            axis.parameter->addItem(tr("(none)"), QString());
        for (const model::ParameterDescriptor& d : parameters_)
            axis.parameter->addItem(tr("%1 (%2)").arg(toQt(d.label), toQt(d.key)), toQt(d.key));
        grid->addWidget(axis.parameter, a + 1, 0);
        grid->addWidget(axis.from, a + 1, 1);
        grid->addWidget(axis.to, a + 1, 2);
        grid->addWidget(axis.step, a + 1, 3);
        connect(axis.parameter, &QComboBox::currentIndexChanged, this, [this, a] {
            startAxis(axes_[a]);
            sync();
        });
        for (QLineEdit* field : {axis.from, axis.to, axis.step})
            connect(field, &QLineEdit::textChanged, this, &SweepDialog::sync);
        startAxis(axis);
    }
    preview_->setObjectName("sweepPreview");
    preview_->setWordWrap(true);
    preview_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    message_->setObjectName("sweepMessage");
    message_->setWordWrap(true);
    message_->setStyleSheet("color: #d32f2f;");
    buttons_->setObjectName("sweepButtons");
    buttons_->button(QDialogButtonBox::Ok)->setText(tr("Run Sweep"));
    connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("Every value from From to To in steps of Step is one run; "
                                    "with two parameters every pair is.")));
    layout->addLayout(grid);
    layout->addWidget(preview_);
    layout->addWidget(message_);
    layout->addWidget(buttons_);
    sync();
}

QString SweepDialog::spec() const {
    return spec_;
}

const model::ParameterDescriptor* SweepDialog::chosen(const Axis& axis) const {
    const std::string key = axis.parameter->currentData().toString().toStdString();
    const auto it = std::find_if(parameters_.begin(), parameters_.end(),
                                 [&key](const auto& d) { return d.key == key; });
    return it == parameters_.end() ? nullptr : &*it;
}

void SweepDialog::startAxis(const Axis& axis) {
    const model::ParameterDescriptor* d = chosen(axis);
    const QString value =
        d == nullptr ? QString() : toQt(run_.find(d->key).value_or(d->defaultValue));
    for (QLineEdit* field : {axis.from, axis.to, axis.step}) {
        const QSignalBlocker blocker(field);
        field->setEnabled(d != nullptr);
        field->setText(field == axis.step ? QString() : value);
    }
    const QSignalBlocker blocker(axis.step);
    if (d != nullptr)
        axis.step->setText(d->type == model::ParameterType::Int ? QStringLiteral("1")
                                                                : QStringLiteral("0.1"));
}

void SweepDialog::sync() {
    spec_.clear();
    model::RunSpec sweep = run_;
    QString error;
    std::vector<std::string> keys;
    for (const Axis& axis : axes_) {
        const model::ParameterDescriptor* d = chosen(axis);
        if (d == nullptr)
            continue;
        if (std::find(keys.begin(), keys.end(), d->key) != keys.end())
            error = tr("Choose two different parameters.");
        keys.push_back(d->key);
        QString range = axis.from->text().trimmed() + ":" + axis.to->text().trimmed();
        if (!axis.step->text().trimmed().isEmpty())
            range += ":" + axis.step->text().trimmed();
        sweep.set(d->key, range.toStdString());
    }
    QString preview;
    if (error.isEmpty()) {
        try {
            const auto scaleOf = [this](std::string_view key) {
                const auto it = std::find_if(parameters_.begin(), parameters_.end(),
                                             [key](const auto& d) { return d.key == key; });
                return it != parameters_.end() && it->type == model::ParameterType::Int
                           ? model::RunSpecSweep::Scale::Integer
                           : model::RunSpecSweep::Scale::Real;
            };
            const std::vector<model::RunSpec> runs = model::RunSpecSweep(sweep, scaleOf).runs();
            const auto nameOf = [](const model::RunSpec& r) { return toQt(*r.find("name")); };
            preview = runs.size() == 1 ? tr("1 run: %1").arg(nameOf(runs.front()))
                                       : tr("%1 runs: %2 … %3")
                                             .arg(runs.size())
                                             .arg(nameOf(runs.front()), nameOf(runs.back()));
        } catch (const model::Error& e) {
            error = toQt(e.message());
        }
    }
    if (error.isEmpty() && check_)
        error = check_(toQt(sweep.text()));
    if (error.isEmpty())
        spec_ = toQt(sweep.text());
    preview_->setText(error.isEmpty() ? preview : QString());
    message_->setText(error);
    message_->setVisible(!error.isEmpty());
    buttons_->button(QDialogButtonBox::Ok)->setEnabled(!spec_.isEmpty());
}

} // namespace coalesce::views
