#pragma once
// A RunComparison (model/data/RunComparison.h) as CSV text, the one format `coalesce compare`'s
// frames.csv and matches.csv and the comparison table's export share. Runs are lettered a, b,
// c, … top to bottom; for two runs the frames header is
// frame,timestep,clusters_a,clusters_b,largest_a,largest_b,ari, for more every run's clusters,
// then every run's largest, then ari_a_b, ari_b_c, … Doubles in their shortest exact form.
// Free functions, no state.

#include "model/data/RunComparison.h"

#include <cstddef>
#include <string>
#include <vector>

namespace coalesce::model::io {

// The columns of framesCsv() for `runs` runs: "frame", "timestep", "clusters_a", …
std::vector<std::string> comparisonFrameColumns(std::size_t runs);
// The header line and one line per frame, each ending in '\n'.
std::string framesCsv(const RunComparison& comparison);
// frame,cluster_a,cluster_b,shared,jaccard: every match of pair `pair` (runs pair, pair + 1),
// frame by frame.
std::string matchesCsv(const RunComparison& comparison, std::size_t pair = 0);
// One value as the files write it.
std::string csvNumber(double value);

} // namespace coalesce::model::io
