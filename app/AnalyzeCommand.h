#pragma once
// `coalesce analyze TRAJ --criterion SPEC [--criterion SPEC...] --out DIR`: runs cluster
// criteria over every frame, tracks the clusters and writes per run DIR/NAME/ with the CSV
// tables (model/io/ClusterRunCsvWriter.h) and the results file the GUI opens.

#include <string>
#include <vector>

namespace coalesce::app {

// What `coalesce analyze --help` prints.
extern const char kAnalyzeUsage[];

int runAnalyzeCommand(const std::vector<std::string>& arguments);

} // namespace coalesce::app
