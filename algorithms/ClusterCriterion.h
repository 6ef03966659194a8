#pragma once
// The one interface of a cluster-detection criterion: its kind, its declared parameters and
// a pure labelling of one frame. Implementations are stateless and thread-safe.

#include "model/Parameters.h"
#include "model/data/ClusterLabels.h"
#include "model/data/ParticleFrame.h"
#include "model/data/ParticleTypes.h"
#include "model/data/ProgressToken.h"

#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace coalesce::algorithms {

class ClusterCriterion {
public:
    virtual ~ClusterCriterion() = default;

    virtual std::string_view kind() const = 0;  // the CLI name, e.g. "distance"
    virtual std::string_view title() const = 0; // for people, e.g. "Distance (Stillinger)"
    virtual const std::vector<model::ParameterDescriptor>& parameters() const = 0;

    // `source` names the trajectory (file) in errors. Throws Error or Cancelled.
    virtual model::ClusterLabels label(const model::ParticleFrame& frame,
                                       const model::ParticleTypes& types,
                                       const model::ParameterValues& values,
                                       model::ProgressToken& progress,
                                       const std::string& source) const = 0;

    // The farthest two particles can be apart and still be linked: cluster geometry walks
    // links up to this length to unwrap clusters across periodic boundaries.
    virtual double linkRange(const model::ParameterValues& values) const = 0;

    // Whether the criterion can cluster molecule centres (molecules=true); one whose
    // parameters describe atoms (per-atom-type potentials) cannot.
    virtual bool supportsMolecules() const { return true; }

    model::ParameterValues parse(std::string_view text) const {
        return model::parseParameters(parameters(), text, std::string(kind()));
    }

    // Declared by every criterion: components smaller than this are monomers, not clusters.
    static model::ParameterDescriptor minSizeParameter() {
        return {"min_size",
                "Minimum cluster size",
                model::ParameterType::Int,
                "2",
                1,
                std::numeric_limits<double>::infinity(),
                true,
                "molecules",
                "Connected groups with fewer molecules count as vapour (label 0)."};
    }
};

} // namespace coalesce::algorithms
