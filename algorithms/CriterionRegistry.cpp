#include "algorithms/CriterionRegistry.h"

#include "algorithms/DistanceCriterion.h"
#include "algorithms/EnergyCriterion.h"
#include "algorithms/GeometricCriterion.h"
#include "model/data/Error.h"

namespace coalesce::algorithms {

CriterionRegistry::CriterionRegistry() {
    criteria_.push_back(std::make_unique<DistanceCriterion>());
    criteria_.push_back(std::make_unique<GeometricCriterion>());
    criteria_.push_back(std::make_unique<EnergyCriterion>());
}

const CriterionRegistry& CriterionRegistry::instance() {
    static const CriterionRegistry registry;
    return registry;
}

const ClusterCriterion* CriterionRegistry::find(std::string_view kind) const {
    for (const auto& criterion : criteria_)
        if (criterion->kind() == kind)
            return criterion.get();
    return nullptr;
}

const ClusterCriterion& CriterionRegistry::get(std::string_view kind) const {
    if (const ClusterCriterion* criterion = find(kind))
        return *criterion;
    std::string known;
    for (const auto& criterion : criteria_)
        known += (known.empty() ? "" : ", ") + std::string(criterion->kind());
    throw model::Error("unknown criterion '" + std::string(kind) + "'; known criteria: " + known,
                       model::ErrorContext::inFile({}, "criterion", std::string(kind)),
                       model::ErrorKind::UnknownKey);
}

} // namespace coalesce::algorithms
