#pragma once
// Test helper: runs the real `coalesce` executable (COALESCE_EXECUTABLE) as a user or a
// script would, with its own cache directory so index caching cannot leak between tests.

#include <QByteArray>
#include <QProcess>
#include <QProcessEnvironment>
#include <QStringList>
#include <functional>
#include <gtest/gtest.h>

namespace coalesce::tests {

struct ProcessResult {
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
};

// Changes to the test's environment for one run (e.g. DISPLAY removed).
using EnvironmentChange = std::function<void(QProcessEnvironment&)>;

inline void startCoalesce(QProcess& process, const QStringList& arguments, const QString& cacheHome,
                          const EnvironmentChange& change = {}) {
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.insert("XDG_CACHE_HOME", cacheHome);
    if (change)
        change(environment);
    process.setProcessEnvironment(environment);
    process.start(COALESCE_EXECUTABLE, arguments);
}

inline ProcessResult runCoalesce(const QStringList& arguments, const QString& cacheHome,
                                 const EnvironmentChange& change = {}) {
    QProcess process;
    startCoalesce(process, arguments, cacheHome, change);
    EXPECT_TRUE(process.waitForFinished(120000));
    return {process.exitCode(), process.readAllStandardOutput(), process.readAllStandardError()};
}

} // namespace coalesce::tests
