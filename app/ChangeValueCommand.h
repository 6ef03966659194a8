#pragma once
// One undoable step "set something to a value": the value before and after and the function
// that applies one, so no edit needs its own command class. Consecutive changes with the same
// non-empty merge key (one field of one object, during one drag) merge into one step.

#include <QString>
#include <QUndoCommand>
#include <functional>
#include <utility>

namespace coalesce::app {

template <typename Value> class ChangeValueCommand : public QUndoCommand {
public:
    using Apply = std::function<void(const Value&)>;

    // `apply` must change the model directly, never push a command: it runs on undo and redo.
    // An empty `mergeKey` never merges (a toggle is a step of its own).
    ChangeValueCommand(const QString& text, QString mergeKey, Value before, Value after,
                       Apply apply, QUndoCommand* parent = nullptr)
        : QUndoCommand(text, parent), mergeKey_(std::move(mergeKey)), before_(std::move(before)),
          after_(std::move(after)), apply_(std::move(apply)) {}

    void undo() override { apply_(before_); }
    void redo() override { apply_(after_); }

    // QUndoStack asks mergeWith() only of commands with the same id; the key tells fields
    // apart, so all value changes share one id.
    static constexpr int kId = 0x436f616c; // "Coal"
    int id() const override { return mergeKey_.isEmpty() ? -1 : kId; }

    bool mergeWith(const QUndoCommand* other) override {
        // Another value type may use the same key text: dynamic_cast tells them apart.
        const auto* next = dynamic_cast<const ChangeValueCommand*>(other);
        if (next == nullptr || next->mergeKey_ != mergeKey_)
            return false;
        after_ = next->after_;
        // A drag that ends where it began is no step at all.
        setObsolete(after_ == before_);
        return true;
    }

    const Value& before() const { return before_; }
    const Value& after() const { return after_; }

private:
    QString mergeKey_;
    Value before_;
    Value after_;
    Apply apply_;
};

} // namespace coalesce::app
