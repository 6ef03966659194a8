#pragma once
// What the main window says about one picked particle: ID, type, position, velocity, every
// column of its frame, and its cluster in each cluster run of its data set; or about one
// picked cluster: its run and number, size, mass, centre, radius of gyration, semi-axes,
// track and growth. One item each.

#include "model/Workbench.h"
#include "model/data/ClusterRun.h"
#include "model/data/ParticleFrame.h"

#include <QStringList>
#include <cstddef>

namespace coalesce::app {

// `index` into `frame`, a frame of data set `dataSet`; empty for an index out of range.
QStringList describeParticle(const model::Workbench& workbench, model::DataSetId dataSet,
                             const model::ParticleFrame& frame, std::size_t index);

// Cluster number `cluster` of the run's frame `runFrame`; empty when the run has no such
// cluster.
QStringList describeCluster(const model::ClusterRun& run, std::size_t runFrame,
                            std::uint32_t cluster);

} // namespace coalesce::app
