#include "algorithms/ClusterRunRequest.h"

#include "algorithms/CriterionRegistry.h"
#include "model/RunSpec.h"
#include "model/data/Error.h"

#include <algorithm>
#include <optional>

namespace coalesce::algorithms {

namespace {

constexpr std::size_t kMaxNameLength = 64;

} // namespace

const std::vector<model::ParameterDescriptor>& ClusterRunRequest::runParameters() {
    static const std::vector<model::ParameterDescriptor> declarations{
        {.key = "molecules",
         .label = "Group atoms into molecules",
         .type = model::ParameterType::Bool,
         .defaultValue = "false",
         .help = "Cluster the centres of mass of the molecules given by the mol column."},
    };
    return declarations;
}

void ClusterRunRequest::checkName(std::string_view name) {
    const bool valid = !name.empty() && name.size() <= kMaxNameLength && name.front() != '.' &&
                       std::all_of(name.begin(), name.end(), [](char c) {
                           return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                                  (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
                       });
    if (!valid)
        throw model::Error("run name '" + std::string(name) +
                               "' must be 1 to 64 letters, digits, '_', '-' or '.' and not start "
                               "with '.'; it names the run's output folder",
                           model::ErrorContext::inFile({}, "name", std::string(name)),
                           model::ErrorKind::Malformed);
}

ClusterRunRequest ClusterRunRequest::parse(std::string_view text) {
    model::RunSpec spec = model::RunSpec::parse(text);
    ClusterRunRequest request;
    request.criterion = &CriterionRegistry::instance().get(spec.kind());
    request.name = spec.take("name").value_or(spec.kind());
    checkName(request.name);
    if (const std::optional<std::string> molecules = spec.take("molecules"))
        request.molecules =
            model::parseParameters(runParameters(), "molecules=" + *molecules, spec.kind())
                .flag("molecules");
    // The run-level keys are valid too: an unknown key's message lists them.
    request.values = model::parseParameters(request.criterion->parameters(), spec.itemText(),
                                            spec.kind(), {"name", "molecules"});
    return request;
}

model::RunSpecSweep ClusterRunRequest::sweepOf(std::string_view text) {
    model::RunSpec spec = model::RunSpec::parse(text);
    const ClusterCriterion& criterion = CriterionRegistry::instance().get(spec.kind());
    const auto scaleOf = [&](std::string_view key) {
        const auto& declared = criterion.parameters();
        const auto it = std::find_if(declared.begin(), declared.end(),
                                     [key](const auto& d) { return d.key == key; });
        if (it == declared.end() && key != "name" && key != "molecules")
            // The parser's message lists every key the spec may have.
            model::parseParameters(declared, std::string(key) + "=0", spec.kind(),
                                   {"name", "molecules"});
        if (it == declared.end() ||
            (it->type != model::ParameterType::Double && it->type != model::ParameterType::Int))
            throw model::Error("run spec '" + spec.text() + "': parameter '" + std::string(key) +
                                   "' is no number and cannot be swept",
                               model::ErrorContext::inFile({}, std::string(key)),
                               model::ErrorKind::Malformed);
        return it->type == model::ParameterType::Int ? model::RunSpecSweep::Scale::Integer
                                                     : model::RunSpecSweep::Scale::Real;
    };
    return model::RunSpecSweep(std::move(spec), scaleOf);
}

std::vector<ClusterRunRequest> ClusterRunRequest::expand(std::string_view text) {
    std::vector<ClusterRunRequest> requests;
    for (const model::RunSpec& run : sweepOf(text).runs())
        requests.push_back(parse(run.text()));
    return requests;
}

std::string ClusterRunRequest::parameterText() const {
    return model::formatParameters(criterion->parameters(), values);
}

std::string ClusterRunRequest::title() const {
    std::string out(criterion->kind());
    for (const auto& d : criterion->parameters())
        if (!d.symbol.empty())
            out += " " + d.symbol + model::formatParameterValue(d, values);
    if (molecules)
        out += " (molecules)";
    return out;
}

} // namespace coalesce::algorithms
