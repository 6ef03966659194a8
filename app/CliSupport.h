#pragma once
// What every headless subcommand shares: Ctrl-C → cancel of the running job, progress
// printed to stderr while a job runs, and the mapping of exceptions to exit codes.

#include "model/data/ProgressToken.h"

#include <functional>
#include <string>

namespace coalesce::app {

enum ExitCode : int { kExitOk = 0, kExitError = 1, kExitUsage = 2, kExitCancelled = 130 };

// Runs `work` with a ProgressToken that Ctrl-C cancels, printing "label: NN %" to stderr
// while it runs (updated in place on a terminal, else a line per 10 %) and "label: done".
// Exceptions leave as they came; the token is shared with the work.
void runWithProgress(const std::string& label,
                     const std::function<void(model::ProgressToken&)>& work);

// Calls `command`, turning model::Error and std::exception into a message on stderr and
// kExitError, model::Cancelled into kExitCancelled.
int guarded(const std::function<int()>& command);

} // namespace coalesce::app
