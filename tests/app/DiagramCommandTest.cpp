// `coalesce diagram`: a session's or a results file's run drawn as SVG, PDF and PNG with the
// JSON line the issue names (tracks, flow_groups, tracks_drawn, crossings_weighted,
// layout_seconds); the session's diagram state and the command line's overrides; refusals of
// corrupt, truncated and newer sessions and of bad options, each with a message and an exit
// status.
#include "model/io/SessionFile.h"
#include "tests/support/AnalyzedDemoSession.h"
#include "tests/support/FileBytes.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <string>

using namespace coalesce;

namespace {

class DiagramCommand : public tests::AnalyzedDemoSession {
protected:
    static tests::ProcessResult run(const QStringList& arguments) {
        return AnalyzedDemoSession::run("diagram", arguments);
    }
    // The JSON line of a successful run.
    nlohmann::json lineOf(const QStringList& arguments) {
        const tests::ProcessResult r = run(arguments);
        EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
        return nlohmann::json::parse(r.out.toStdString(), nullptr, false);
    }
};

} // namespace

TEST_F(DiagramCommand, ASessionsActiveRunIsDrawnWithItsFiguresInOneJsonLine) {
    const nlohmann::json line = lineOf({session_, "--out", out("tw.svg")});
    ASSERT_TRUE(line.is_object());
    // The geometric run of the demo (see `coalesce analyze`'s summary).
    EXPECT_EQ(line["tracks"], 2376);
    EXPECT_EQ(line["flow_groups"], 11028);
    EXPECT_GT(line["tracks_drawn"].get<int>(), 50); // the default filter's
    EXPECT_LT(line["tracks_drawn"].get<int>(), 2376);
    EXPECT_GE(line["layout_seconds"].get<double>(), 0.0);
    EXPECT_EQ(line["order"], "layout");
    // The layout is never worse than ID order, and on the demo much better.
    EXPECT_LT(line["crossings_weighted"].get<double>(),
              line["crossings_weighted_id"].get<double>());
    const std::string svg = tests::readFileBytes(out("tw.svg").toStdString());
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find("<path"), std::string::npos);
}

TEST_F(DiagramCommand, OrderFramesAndFilterOverrideTheSession) {
    const nlohmann::json all = lineOf({session_, "--out", out("all.png"), "--order", "id"});
    EXPECT_EQ(all["order"], "id");
    EXPECT_EQ(all["crossings_weighted"], all["crossings_weighted_id"]);
    const nlohmann::json window =
        lineOf({session_, "--out", out("window.png"), "--frames", "40:60"});
    EXPECT_LT(window["tracks_drawn"].get<int>(), all["tracks_drawn"].get<int>());
    const nlohmann::json looser =
        lineOf({session_, "--out", out("looser.png"), "--filter", "min_track_size=4"});
    EXPECT_GT(looser["tracks_drawn"].get<int>(), all["tracks_drawn"].get<int>());
    const QImage image(out("window.png"));
    EXPECT_EQ(image.size(), QSize(1600, 900));
    const nlohmann::json other =
        lineOf({session_, "--run", "d", "--out", out("d.pdf"), "--size", "800x400"});
    EXPECT_EQ(other["tracks"], 40526);
    EXPECT_TRUE(tests::readFileBytes(out("d.pdf").toStdString()).starts_with("%PDF"));
}

TEST_F(DiagramCommand, AResultsFileIsDrawnAlone) {
    const nlohmann::json line =
        lineOf({folder_->filePath("runs/tw/results.coalesce-run"), "--out", out("file.png")});
    EXPECT_EQ(line["tracks"], 2376);
    const tests::ProcessResult wrong = run(
        {folder_->filePath("runs/tw/results.coalesce-run"), "--run", "d", "--out", out("no.png")});
    EXPECT_EQ(wrong.exitCode, 1);
    EXPECT_TRUE(wrong.err.contains("holds the run 'tw', not 'd'")) << wrong.err.toStdString();
}

TEST_F(DiagramCommand, CorruptTruncatedAndNewerSessionsAreRefused) {
    for (const auto& d : damagedSessions()) {
        const tests::ProcessResult r = run({d.path, "--out", out("refused.svg")});
        EXPECT_EQ(r.exitCode, 1) << d.path.toStdString();
        EXPECT_TRUE(r.err.contains(d.path.toUtf8())) << r.err.toStdString();
        EXPECT_NE(r.err.toStdString().find(d.says), std::string::npos) << r.err.toStdString();
        EXPECT_FALSE(QFile::exists(out("refused.svg"))) << d.path.toStdString();
    }
}

TEST_F(DiagramCommand, BadOptionsAreUsageErrorsAndAMissingRunAnError) {
    EXPECT_EQ(run({session_, "--out", out("x.gif")}).exitCode, 2);
    EXPECT_EQ(run({session_, "--out", out("x.svg"), "--order", "random"}).exitCode, 2);
    EXPECT_EQ(run({session_, "--out", out("x.svg"), "--frames", "9:3"}).exitCode, 2);
    const tests::ProcessResult filter =
        run({session_, "--out", out("x.svg"), "--filter", "size=3"});
    EXPECT_EQ(filter.exitCode, 2);
    EXPECT_TRUE(filter.err.contains("min_track_size")) << filter.err.toStdString();
    EXPECT_EQ(run({session_}).exitCode, 2);
    const tests::ProcessResult past = run({session_, "--out", out("x.svg"), "--frames", "0:500"});
    EXPECT_EQ(past.exitCode, 1);
    EXPECT_TRUE(past.err.contains("101 frames")) << past.err.toStdString();
    const tests::ProcessResult missing = run({session_, "--run", "nope", "--out", out("x.svg")});
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_TRUE(missing.err.contains("no run named 'nope'")) << missing.err.toStdString();
}
