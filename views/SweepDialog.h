#pragma once
// Sets up a parameter sweep of one run (ARCHITECTURE.md §5): one or two of its criterion's
// numeric parameters, each with From, To and Step, generated from the criterion's declarations.
// Gives the sweep spec, the run's spec with each swept item "A:B:STEP" (model/RunSpecSweep),
// which the criteria panel asks to be computed. Never runs anything itself. GUI thread only.

#include "model/Parameters.h"
#include "model/RunSpec.h"

#include <QDialog>
#include <QString>
#include <array>
#include <functional>
#include <vector>

class QComboBox;
class QDialogButtonBox;
class QLabel;
class QLineEdit;

namespace coalesce::views {

class SweepDialog : public QDialog {
    Q_OBJECT

public:
    // Why a spec cannot run (empty: it can), as the analysis would say.
    using SpecError = std::function<QString(const QString& spec)>;

    // `run` is the run to sweep (its items give each range's start), `parameters` its
    // criterion's declarations (the Double and Int ones are offered).
    SweepDialog(model::RunSpec run, const std::vector<model::ParameterDescriptor>& parameters,
                SpecError check, QWidget* parent = nullptr);

    // The sweep spec; empty while the fields do not make a valid sweep.
    QString spec() const;

private:
    struct Axis {
        QComboBox* parameter;
        QLineEdit* from;
        QLineEdit* to;
        QLineEdit* step;
    };
    // The chosen parameter's declaration; nullptr for "none".
    const model::ParameterDescriptor* chosen(const Axis& axis) const;
    // A newly chosen parameter's fields start at its value in the run: one point.
    void startAxis(const Axis& axis);
    void sync();

    model::RunSpec run_;
    std::vector<model::ParameterDescriptor> parameters_; // the numeric ones
    SpecError check_;
    std::array<Axis, 2> axes_{};
    QLabel* preview_;
    QLabel* message_;
    QDialogButtonBox* buttons_;
    QString spec_; // valid, or empty
};

} // namespace coalesce::views
