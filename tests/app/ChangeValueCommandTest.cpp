// The generic undo command: undo and redo apply the values, consecutive changes of one field
// merge into one step, and nothing else merges.
#include "app/ChangeValueCommand.h"

#include <QUndoStack>
#include <gtest/gtest.h>

namespace coalesce::app {
namespace {

class ChangeValueCommandTest : public ::testing::Test {
protected:
    double value_ = 1.0;
    QUndoStack stack_;

    // What an edit does: push a step from the current value to `after`.
    void change(double after, const QString& key, const QString& text = QStringLiteral("Radius")) {
        stack_.push(new ChangeValueCommand<double>(text, key, value_, after,
                                                   [this](const double& v) { value_ = v; }));
    }
};

TEST_F(ChangeValueCommandTest, PushingAppliesTheNewValueAndUndoTheOld) {
    change(2.0, {});
    EXPECT_EQ(value_, 2.0);
    stack_.undo();
    EXPECT_EQ(value_, 1.0);
    stack_.redo();
    EXPECT_EQ(value_, 2.0);
}

TEST_F(ChangeValueCommandTest, ConsecutiveChangesWithTheSameKeyMergeIntoOneStep) {
    for (double v : {1.1, 1.2, 1.3, 1.4, 1.5})
        change(v, QStringLiteral("radius/1/0"));
    EXPECT_EQ(stack_.count(), 1);
    EXPECT_EQ(stack_.undoText(), QStringLiteral("Radius"));
    stack_.undo();
    EXPECT_EQ(value_, 1.0); // the value before the first change, not before the last
    stack_.redo();
    EXPECT_EQ(value_, 1.5);
}

TEST_F(ChangeValueCommandTest, ChangesWithDifferentKeysStayStepsOfTheirOwn) {
    change(2.0, QStringLiteral("radius/1/0"));
    change(3.0, QStringLiteral("radius/1/1"));
    EXPECT_EQ(stack_.count(), 2);
    stack_.undo();
    EXPECT_EQ(value_, 2.0);
}

TEST_F(ChangeValueCommandTest, ChangesWithoutAKeyNeverMerge) {
    change(2.0, {}, QStringLiteral("Depth Cueing"));
    change(1.0, {}, QStringLiteral("Depth Cueing"));
    EXPECT_EQ(stack_.count(), 2);
}

TEST_F(ChangeValueCommandTest, ACommandOfAnotherValueTypeWithTheSameKeyDoesNotMerge) {
    change(2.0, QStringLiteral("shared"));
    int other = 0;
    stack_.push(new ChangeValueCommand<int>(QStringLiteral("Other"), QStringLiteral("shared"), 0, 1,
                                            [&other](const int& v) { other = v; }));
    EXPECT_EQ(stack_.count(), 2);
    EXPECT_EQ(other, 1);
}

TEST_F(ChangeValueCommandTest, ADragBackToWhereItBeganLeavesNoStep) {
    change(1.5, QStringLiteral("radius/1/0"));
    change(1.0, QStringLiteral("radius/1/0"));
    EXPECT_EQ(stack_.count(), 0);
    EXPECT_FALSE(stack_.canUndo());
    EXPECT_EQ(value_, 1.0);
}

TEST_F(ChangeValueCommandTest, AStepAfterAnUndoneOneDoesNotMergeIntoIt) {
    change(2.0, QStringLiteral("radius/1/0"));
    stack_.undo();
    change(3.0, QStringLiteral("radius/1/0"));
    EXPECT_EQ(stack_.count(), 1);
    stack_.undo();
    EXPECT_EQ(value_, 1.0);
}

} // namespace
} // namespace coalesce::app
