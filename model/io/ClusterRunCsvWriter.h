#pragma once
// Writes a ClusterRun as the CSV tables of `coalesce analyze` into one folder: labels.csv
// (header exactly "frame,timestep,id,cluster", rows sorted by frame then id), clusters.csv,
// tracks.csv, events.csv, flowgroups.csv, track_flows.csv, observables.csv,
// size_distribution.csv, growth.csv, mfpt.csv (header exactly "size,tau": the first passage
// time of every size) and observables_summary.csv (one row per nucleation-rate method,
// `threshold` and `mfpt`; its `window` column says whether window_first/window_last are frames
// or sizes; units are quoted, they may hold commas). Frames are 0-based indices into the
// trajectory; counts, times and masses read back exactly, cluster geometry to float precision
// (the positions it comes from carry no more). Each file is written atomically.
// Stateless; call from any thread.

#include "model/data/Artefacts.h"
#include "model/data/ClusterRun.h"
#include "model/data/ProgressToken.h"

#include <functional>
#include <set>
#include <string>
#include <vector>

namespace coalesce::model::io {

// Whether a flow group passes the run's display filter (flowgroups.csv's `kept` column).
using FlowGroupPredicate = std::function<bool(const FlowGroup&)>;

// The tables come in groups a caller may choose from: labels (labels.csv), clusters
// (clusters.csv), tracks (tracks.csv, events.csv), flowgroups (flowgroups.csv,
// track_flows.csv), observables (observables.csv, size_distribution.csv, growth.csv,
// mfpt.csv, observables_summary.csv).
const std::vector<std::string>& clusterRunTableGroups();

// Writes the chosen groups (empty: all). `directory` must exist. Throws Error naming the file
// for any write failure, Cancelled when `progress` is cancelled (files written so far stay
// complete, the current one is not created). Progress counts the run's frames.
void writeClusterRunCsv(const ClusterRun& run, const std::string& directory,
                        const FlowGroupPredicate& keepsFlowGroup, ProgressToken& progress,
                        const std::set<std::string, std::less<>>& groups = {});

// artefacts.csv (header exactly "kind,frame,tracks,score"): one row per artefact in rank order,
// kind as artefactKindName(), tracks space-separated as events.csv lists them. Atomic; throws
// Error naming the file.
void writeArtefactsCsv(const Artefacts& artefacts, const std::string& directory);

} // namespace coalesce::model::io
