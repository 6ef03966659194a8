// The GUI started where no window can open: a one-line message that says why and how to work
// headless, exit status 1, never Qt's abort in its platform start-up. Runs the real executable.
#include "tests/support/CoalesceProcess.h"

#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace coalesce;

namespace {

const QString kDemo = QStringLiteral(COALESCE_TEST_DATA_DIR "/dev-small/traj.dump.gz");

class DisplayProbe : public ::testing::Test {
protected:
    QTemporaryDir cache;
    tests::ProcessResult startGui(const QStringList& arguments, const QString& display) {
        return tests::runCoalesce(arguments, cache.path(), [&](QProcessEnvironment& environment) {
            environment.remove("WAYLAND_DISPLAY");
            environment.remove("QT_QPA_PLATFORM");
            if (display.isEmpty())
                environment.remove("DISPLAY");
            else
                environment.insert("DISPLAY", display);
        });
    }
};

void expectHeadlessAdvice(const tests::ProcessResult& r, const QByteArray& why) {
    EXPECT_EQ(r.exitCode, 1) << r.err.toStdString();
    EXPECT_TRUE(r.err.startsWith("coalesce: cannot open the application's window: " + why))
        << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("`coalesce render`")) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("xvfb-run -a coalesce")) << r.err.toStdString();
    EXPECT_EQ(r.err.count('\n'), 1) << r.err.toStdString();
}

} // namespace

TEST_F(DisplayProbe, WithoutADisplayTheGuiSaysHowToWorkHeadless) {
    expectHeadlessAdvice(startGui({kDemo}, {}), "no display (DISPLAY is not set)");
    expectHeadlessAdvice(startGui({}, {}), "no display (DISPLAY is not set)");
}

TEST_F(DisplayProbe, AnXServerThatDoesNotAnswerIsReportedLikeNoDisplay) {
    // A display number no X server of this machine uses.
    expectHeadlessAdvice(startGui({kDemo}, ":4711"),
                         "cannot connect to the X server at DISPLAY=:4711");
}
