#pragma once
// `coalesce compare SESSION_OR_DIR [--runs A,B] --out DIR`: how alike two cluster runs of one
// trajectory are, frame by frame (algorithms/PartitionComparison.h): DIR/frames.csv with the
// clusters, largest cluster and adjusted Rand index of every frame of A whose timestep B has,
// and DIR/matches.csv with every pair of clusters sharing particles; without --runs a session's
// comparison set-up names the two. Qt Core only.

#include <string>
#include <vector>

namespace coalesce::app {

extern const char kCompareUsage[];

// The arguments after "compare".
int runCompareCommand(const std::vector<std::string>& arguments);

} // namespace coalesce::app
