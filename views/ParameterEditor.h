#pragma once
// A form generated from parameter declarations (ARCHITECTURE.md §2: one declaration drives the
// editor, the CLI and sessions): one field per descriptor, validated by the same parser the
// CLI uses, reading and writing the canonical "key=value,..." text. GUI thread only.

#include "model/Parameters.h"

#include <QString>
#include <QStringList>
#include <QWidget>
#include <optional>
#include <vector>

class QFormLayout;
class QLabel;

namespace coalesce::views {

class ParameterEditor : public QWidget {
    Q_OBJECT

public:
    explicit ParameterEditor(QWidget* parent = nullptr);

    // Replaces the form by one field per declaration, each at its default. `owner` names the
    // algorithm in messages, as the CLI does ("geometric: parameter 'cutoff' ...").
    void setDeclarations(std::vector<model::ParameterDescriptor> declarations,
                         const QString& owner);
    const std::vector<model::ParameterDescriptor>& declarations() const { return declarations_; }

    // Every parameter as canonical text (model::formatParameters); empty while a field is
    // invalid (isValid() tells that apart from a form without parameters).
    QString text() const;
    // Fills the form from "key=value,..." text; keys left out get their defaults. Text the
    // parser rejects (unknown key, bad value) changes nothing: the editor shows the message
    // until the next edit and returns it; empty on success.
    QString setText(const QString& text);

    bool isValid() const { return values_.has_value(); }
    // Why the form is invalid, one line per invalid field naming it and its range; empty
    // when valid.
    QString errorText() const { return fieldErrors_.join('\n'); }
    // The field editing `key` (a QLineEdit, QSpinBox or QCheckBox, named after the key);
    // nullptr for an undeclared key.
    QWidget* field(const QString& key) const;

public Q_SLOTS:
    void resetToDefaults();

Q_SIGNALS:
    // After every change of a value, by the user or by setText().
    void changed();
    void validityChanged(bool valid);

private:
    QWidget* createField(const model::ParameterDescriptor& declaration);
    // The field's value as the user wrote it, in the parser's syntax.
    QString rawValue(std::size_t index) const;
    void showValue(std::size_t index, const QString& value);
    // Re-parses every field, marks the invalid ones and emits the signals.
    void validate();
    void markField(std::size_t index, const QString& error);
    void showMessage();

    std::vector<model::ParameterDescriptor> declarations_;
    std::string owner_;
    std::vector<QWidget*> fields_; // per declaration
    QFormLayout* form_;
    QLabel* message_;
    std::optional<model::ParameterValues> values_; // of the form, when valid
    QStringList fieldErrors_;
    QString loadError_;    // from the last failed setText(), until the next edit
    bool filling_ = false; // setText() is writing the fields: validate once at its end
};

} // namespace coalesce::views
