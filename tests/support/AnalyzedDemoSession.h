#pragma once
// A GoogleTest fixture for subcommands that read what `coalesce analyze` wrote: once per test
// suite, the demo trajectory analysed with two runs, tw (geometric d=1.5) and d (distance
// d=1.5), into folder()/runs/NAME/results.coalesce-run, with a session naming both at
// session_, and damaged copies of that session. Runs the real executable (COALESCE_EXECUTABLE).

#include "tests/support/CoalesceProcess.h"
#include "tests/support/FileBytes.h"

#include <QStringList>
#include <QTemporaryDir>
#include <gtest/gtest.h>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace coalesce::tests {

class AnalyzedDemoSession : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        folder_ = new QTemporaryDir;
        session_ = folder_->filePath("demo.coalesce-session");
        const ProcessResult r = runCoalesce(
            {"analyze", QStringLiteral(COALESCE_TEST_DATA_DIR "/dev-small/traj.dump.gz"),
             "--criterion", "geometric:cutoff=1.5,name=tw", "--criterion",
             "distance:cutoff=1.5,name=d", "--out", folder_->filePath("runs"), "--tables",
             "results", "--session", session_},
            folder_->filePath("cache"));
        ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    }
    static void TearDownTestSuite() {
        delete folder_;
        folder_ = nullptr;
    }

    // `coalesce SUBCOMMAND ARGUMENTS...`.
    static ProcessResult run(const QString& subcommand, const QStringList& arguments) {
        return runCoalesce(QStringList{subcommand} + arguments, folder_->filePath("cache"));
    }
    static QString out(const QString& name) { return folder_->filePath(name); }

    // The session damaged as readers must refuse it: cut in half, from a newer Coalesce, with
    // a field out of its domain; written beside it as `name`, with what the message must say.
    struct DamagedSession {
        QString path;
        std::string says; // besides the file's path; empty: nothing more
    };
    static std::vector<DamagedSession> damagedSessions() {
        const std::string text = readFileBytes(session_.toStdString());
        nlohmann::json newer = nlohmann::json::parse(text);
        newer["version"] = 99;
        nlohmann::json corrupt = nlohmann::json::parse(text);
        corrupt["dataSets"][0]["runs"][0]["diagram"] = {{"order", "sideways"}};
        const std::pair<const char*, std::string> files[] = {
            {"truncated.coalesce-session", text.substr(0, text.size() / 2)},
            {"newer.coalesce-session", newer.dump()},
            {"corrupt.coalesce-session", corrupt.dump()}};
        const char* says[] = {"", "newer", "diagram.order"};
        std::vector<DamagedSession> damaged;
        for (std::size_t i = 0; i < std::size(files); ++i) {
            const QString path = out(QString::fromLatin1(files[i].first));
            writeFileBytes(path.toStdString(), files[i].second);
            damaged.push_back({path, says[i]});
        }
        return damaged;
    }

    static inline QTemporaryDir* folder_ = nullptr;
    static inline QString session_;
};

} // namespace coalesce::tests
