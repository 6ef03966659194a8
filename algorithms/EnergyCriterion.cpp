#include "algorithms/EnergyCriterion.h"

#include "algorithms/NeighbourGrid.h"
#include "algorithms/UnionFind.h"
#include "model/data/Error.h"

#include <cmath>

namespace coalesce::algorithms {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A per-type list holds one value for every type, or a single value for all of them.
std::vector<double> perType(const model::ParameterValues& values, std::string_view key,
                            const model::ParticleTypes& types, const std::string& source) {
    std::vector<double> list = values.perType(key);
    if (list.size() == 1)
        list.assign(types.size(), list.front());
    if (list.size() != types.size())
        throw model::Error("parameter '" + std::string(key) + "' lists " +
                               std::to_string(list.size()) + " values but the trajectory has " +
                               std::to_string(types.size()) + " particle types",
                           model::ErrorContext::inFile(source, std::string(key)));
    return list;
}

} // namespace

const std::vector<model::ParameterDescriptor>& EnergyCriterion::parameters() const {
    static const std::vector<model::ParameterDescriptor> declarations{
        {.key = "epsilon",
         .label = "LJ epsilon per type",
         .type = model::ParameterType::PerTypeDoubles,
         .defaultValue = "1",
         .minimum = 0.0,
         .maximum = kInfinity,
         .minimumInclusive = false,
         .unit = "energy",
         .help = "Well depth per type; pairs use sqrt(eps_i eps_j).",
         .symbol = "ε="},
        {.key = "sigma",
         .label = "LJ sigma per type",
         .type = model::ParameterType::PerTypeDoubles,
         .defaultValue = "1",
         .minimum = 0.0,
         .maximum = kInfinity,
         .minimumInclusive = false,
         .unit = "length",
         .help = "Size per type; pairs use (sigma_i + sigma_j) / 2."},
        {.key = "rc",
         .label = "Potential cut-off",
         .type = model::ParameterType::Double,
         .defaultValue = "2.5",
         .minimum = 0.0,
         .maximum = kInfinity,
         .minimumInclusive = false,
         .unit = "sigma_ij",
         .help = "Pairs at or beyond rc sigma_ij do not interact.",
         .symbol = "rc="},
        {.key = "shift",
         .label = "Shift potential",
         .type = model::ParameterType::Bool,
         .defaultValue = "false",
         .help = "Subtract U_LJ(rc) so that the potential is 0 at the cut-off."},
        {.key = "mass",
         .label = "Mass per type",
         .type = model::ParameterType::PerTypeDoubles,
         .defaultValue = "",
         .minimum = 0.0,
         .maximum = kInfinity,
         .minimumInclusive = false,
         .unit = "mass",
         .help = "Empty: the masses of the particle type table."},
        minSizeParameter(),
    };
    return declarations;
}

namespace {

struct PairParameters {
    double epsilon4, sigma2, cutoff2, shift, halfMu;
};

class EnergyPass : public CriterionPass {
public:
    // `table` holds the parameters of every pair of the frame's own type indices.
    EnergyPass(const model::ParticleFrame& frame, std::vector<PairParameters> table, double cutoff,
               std::size_t minSize)
        : frame_(frame), types_(frame.typeNames.size()), table_(std::move(table)), cutoff_(cutoff),
          components_(frame.size()), minSize_(minSize) {}

    double cutoff() const override { return cutoff_; }
    void consume(unsigned, std::span<const NeighbourPair> batch) override {
        for (const NeighbourPair& pair : batch)
            if (bound(pair))
                components_.unite(pair.i, pair.j);
    }
    model::ClusterLabels finish() override {
        return model::ClusterLabels(components_.representatives(), minSize_);
    }

private:
    bool bound(const NeighbourPair& pair) const {
        const PairParameters& p =
            table_[frame_.typeIndices[pair.i] * types_ + frame_.typeIndices[pair.j]];
        if (!(pair.r2 < p.cutoff2))
            return false;
        const double s2 = p.sigma2 / pair.r2;
        const double sr6 = s2 * s2 * s2;
        const double potential = p.epsilon4 * (sr6 * sr6 - sr6) - p.shift;
        const glm::dvec3 dv = frame_.velocities[pair.i] - frame_.velocities[pair.j];
        const double kinetic = p.halfMu * glm::dot(dv, dv);
        return potential + kinetic < 0.0;
    }

    const model::ParticleFrame& frame_;
    std::size_t types_;
    std::vector<PairParameters> table_;
    double cutoff_;
    UnionFind components_;
    std::size_t minSize_;
};

} // namespace

std::unique_ptr<CriterionPass> EnergyCriterion::begin(const model::ParticleFrame& frame,
                                                      const model::ParticleTypes& types,
                                                      const model::ParameterValues& values,
                                                      const std::string& source) const {
    if (!frame.hasVelocities())
        throw model::Error("the energy (Hill) criterion needs velocities, but the frame at "
                           "timestep " +
                               std::to_string(frame.timestep) + " has none",
                           model::ErrorContext::inFile(source, "vx vy vz"));
    const std::vector<double> epsilon = perType(values, "epsilon", types, source);
    const std::vector<double> sigma = perType(values, "sigma", types, source);
    std::vector<double> mass;
    if (values.perType("mass").empty())
        for (const auto& type : types.all())
            mass.push_back(type.mass);
    else
        mass = perType(values, "mass", types, source);
    const double rc = values.real("rc");
    const bool shift = values.flag("shift");

    // Pair tables over the frame's own type indices.
    const std::size_t nt = frame.typeNames.size();
    std::vector<std::size_t> typeOf(nt);
    for (std::size_t k = 0; k < nt; ++k) {
        const auto index = types.find(frame.typeNames[k]);
        if (!index)
            throw model::Error("particle type '" + frame.typeNames[k] +
                                   "' is missing from the type table",
                               model::ErrorContext::inFile(source, "type", frame.typeNames[k]));
        if (!(mass[*index] > 0.0))
            throw model::Error("particle type '" + frame.typeNames[k] + "' has no positive mass",
                               model::ErrorContext::inFile(source, "mass", frame.typeNames[k]));
        typeOf[k] = *index;
    }
    std::vector<PairParameters> table(nt * nt);
    double maxCutoff = 0.0;
    for (std::size_t a = 0; a < nt; ++a)
        for (std::size_t b = 0; b < nt; ++b) {
            const std::size_t ta = typeOf[a], tb = typeOf[b];
            const double eps = std::sqrt(epsilon[ta] * epsilon[tb]);
            const double sig = 0.5 * (sigma[ta] + sigma[tb]);
            const double cut = rc * sig;
            const double sr6 = std::pow(sig / cut, 6);
            table[a * nt + b] = {4.0 * eps, sig * sig, cut * cut,
                                 shift ? 4.0 * eps * (sr6 * sr6 - sr6) : 0.0,
                                 0.5 * mass[ta] * mass[tb] / (mass[ta] + mass[tb])};
            maxCutoff = std::max(maxCutoff, cut);
        }

    return std::make_unique<EnergyPass>(frame, std::move(table), maxCutoff,
                                        static_cast<std::size_t>(values.integer("min_size")));
}

} // namespace coalesce::algorithms
