#pragma once
// Whether compared runs form a parameter sweep (ARCHITECTURE.md §7): one criterion kind whose
// canonical parameters ("key=value,...", model::ClusterRunInfo::parameters) differ in exactly
// one key with a number for every run. Derived from the runs alone, no state of its own. Pure
// functions, any thread.

#include "model/data/ClusterRun.h"

#include <optional>
#include <string>
#include <vector>

namespace coalesce::views {

struct RunSweep {
    std::string key;            // the swept parameter, e.g. "cutoff"
    std::vector<double> values; // its value per run, in the runs' order
};

// nullopt for fewer than two runs, runs of different kinds or molecule grouping, parameters
// that differ in no key or in several, or a swept value that is not a number (a per-type list).
std::optional<RunSweep> findRunSweep(const std::vector<const model::ClusterRunInfo*>& runs);

// The value of `key` in canonical parameter text; nullopt when the text lacks it.
std::optional<std::string> parameterValue(const std::string& parameters, const std::string& key);

} // namespace coalesce::views
