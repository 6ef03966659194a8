#pragma once
// Writes a ClusterRun as the CSV tables of `coalesce analyze` into one folder: labels.csv
// (header exactly "frame,timestep,id,cluster", rows sorted by frame then id), clusters.csv,
// tracks.csv, events.csv, flowgroups.csv, track_flows.csv, observables.csv,
// size_distribution.csv and growth.csv. Frames are 0-based indices into the trajectory;
// numbers are written so that they read back exactly. Each file is written atomically.
// Stateless; call from any thread.

#include "model/data/ClusterRun.h"
#include "model/data/ProgressToken.h"

#include <functional>
#include <string>

namespace coalesce::model::io {

// Whether a flow group passes the run's display filter (flowgroups.csv's `kept` column).
using FlowGroupPredicate = std::function<bool(const FlowGroup&)>;

// `directory` must exist. Throws Error naming the file for any write failure, Cancelled
// when `progress` is cancelled (files written so far stay complete, the current one is not
// created). Progress counts the run's frames.
void writeClusterRunCsv(const ClusterRun& run, const std::string& directory,
                        const FlowGroupPredicate& keepsFlowGroup, ProgressToken& progress);

} // namespace coalesce::model::io
