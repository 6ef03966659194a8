#pragma once
// One criterion run as a user asks for it, read from a model::RunSpec, the one syntax the CLI,
// the criteria editor and sessions share, e.g. "geometric:cutoff=1.5,neighbours=4,name=tw".
// Besides the criterion's own parameters every run takes `name=` (default: the kind; the
// run's output folder, so letters, digits, '_', '-', '.') and `molecules=` (group atoms by
// their mol ID and cluster the molecules' centres). A spec may sweep one or two numeric
// parameters ("cutoff=1.3:1.7:0.05", model/RunSpecSweep.h): expand() gives its runs. Plain
// value; thread-safe to share.

#include "algorithms/ClusterCriterion.h"
#include "model/Parameters.h"
#include "model/RunSpecSweep.h"

#include <string>
#include <string_view>
#include <vector>

namespace coalesce::algorithms {

struct ClusterRunRequest {
    const ClusterCriterion* criterion = nullptr; // from CriterionRegistry, never null once parsed
    model::ParameterValues values;               // the criterion's parameters
    std::string name;
    bool molecules = false;

    // Throws model::Error listing the known kinds or the valid keys and ranges (its kind says
    // which: UnknownKey, OutOfRange, Malformed, Duplicate).
    static ClusterRunRequest parse(std::string_view spec);
    // Every run of `spec`: one per point of its sweep, in sweep order (the first swept key
    // outermost), each exactly parse() of that point's spec; a spec sweeping nothing is
    // [parse(spec)]. Throws as parse() and as model::RunSpecSweep, and Malformed for a swept
    // key that is no Double or Int parameter of the criterion.
    static std::vector<ClusterRunRequest> expand(std::string_view spec);
    // The sweep of `spec` with the criterion's scales (the specs of its runs unparsed).
    static model::RunSpecSweep sweepOf(std::string_view spec);
    // The keys every run takes besides its criterion's (shown by `coalesce help criteria`
    // and the editor); `name` is free text and documented there.
    static const std::vector<model::ParameterDescriptor>& runParameters();
    // Throws model::Error unless `name` can be a folder name.
    static void checkName(std::string_view name);

    // Every criterion parameter as canonical "key=value,..." text.
    std::string parameterText() const;
    // For people: the kind and the parameters that declare a symbol, "geometric d=1.5 n≥4".
    std::string title() const;
};

} // namespace coalesce::algorithms
