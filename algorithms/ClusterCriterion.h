#pragma once
// The one interface of a cluster-detection criterion: its kind, its declared parameters and
// a pure labelling of one frame. Implementations are stateless and thread-safe.
//
// A labelling is a pass that consumes the frame's neighbour pairs: the criterion says how far
// it needs to look, and a caller labelling one frame with several criteria can feed several
// passes from one search (labelWithEach).

#include "algorithms/NeighbourGrid.h"
#include "model/Parameters.h"
#include "model/data/ClusterLabels.h"
#include "model/data/ParticleFrame.h"
#include "model/data/ParticleTypes.h"
#include "model/data/ProgressToken.h"

#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace coalesce::algorithms {

// One frame being labelled by one criterion.
class CriterionPass {
public:
    virtual ~CriterionPass() = default;
    // Every pair closer than this (strictly) reaches consume(); so may farther ones (from a
    // search shared with a pass that looks farther), which the pass must ignore.
    virtual double cutoff() const = 0;
    // Once, before the first consume(): the search hands pairs to `threads` workers.
    virtual void prepare(unsigned threads) { (void)threads; }
    // As a NeighbourGrid::PairVisitor: calls with one thread index come one after another,
    // calls with different ones concurrently; must not throw.
    virtual void consume(unsigned thread, std::span<const NeighbourPair> batch) = 0;
    // Once, after the last pair.
    virtual model::ClusterLabels finish() = 0;
};

class ClusterCriterion {
public:
    virtual ~ClusterCriterion() = default;

    virtual std::string_view kind() const = 0;  // the CLI name, e.g. "distance"
    virtual std::string_view title() const = 0; // for people, e.g. "Distance (Stillinger)"
    virtual const std::vector<model::ParameterDescriptor>& parameters() const = 0;

    // Starts labelling `frame`, which must outlive the pass. Throws Error (naming `source`, the
    // trajectory) when the frame cannot be labelled with these values.
    virtual std::unique_ptr<CriterionPass> begin(const model::ParticleFrame& frame,
                                                 const model::ParticleTypes& types,
                                                 const model::ParameterValues& values,
                                                 const std::string& source) const = 0;

    // This criterion alone on one frame (labelWithEach() labels with several). Throws Error
    // or Cancelled.
    model::ClusterLabels label(const model::ParticleFrame& frame, const model::ParticleTypes& types,
                               const model::ParameterValues& values, model::ProgressToken& progress,
                               const std::string& source) const;

    // The farthest two particles can be apart and still be linked: cluster geometry walks
    // links up to this length to unwrap clusters across periodic boundaries.
    virtual double linkRange(const model::ParameterValues& values) const = 0;

    // Whether the criterion can cluster molecule centres (molecules=true); one whose
    // parameters describe atoms (per-atom-type potentials) cannot.
    virtual bool supportsMolecules() const { return true; }

    model::ParameterValues parse(std::string_view text) const {
        return model::parseParameters(parameters(), text, std::string(kind()));
    }

    // The strict distance cut-off of the geometric criteria (d= in titles); `label` and `help`
    // say what it links in that criterion.
    static model::ParameterDescriptor cutoffParameter(std::string label, std::string help) {
        return {.key = "cutoff",
                .label = std::move(label),
                .type = model::ParameterType::Double,
                .defaultValue = "1.5",
                .minimum = 0.0,
                .maximum = std::numeric_limits<double>::infinity(),
                .minimumInclusive = false,
                .unit = "length",
                .help = std::move(help),
                .symbol = "d="};
    }

    // Declared by every criterion: components smaller than this are monomers, not clusters.
    static model::ParameterDescriptor minSizeParameter() {
        return {.key = "min_size",
                .label = "Minimum cluster size",
                .type = model::ParameterType::Int,
                .defaultValue = "2",
                .minimum = 1,
                .maximum = std::numeric_limits<double>::infinity(),
                .unit = "molecules",
                .help = "Connected groups with fewer molecules count as vapour (label 0)."};
    }
};

} // namespace coalesce::algorithms
