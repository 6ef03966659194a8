#include "algorithms/ClusterRunRequest.h"

#include "algorithms/CriterionRegistry.h"
#include "model/data/Error.h"

#include <algorithm>

namespace coalesce::algorithms {

namespace {

constexpr std::size_t kMaxNameLength = 64;

// Takes the item "key=value" out of the comma-separated `text` (into `value`, `found`)
// and returns the other items.
std::string extract(std::string_view text, std::string_view key, std::string& value, bool& found) {
    std::string rest;
    found = false;
    for (const model::ParameterItem& item : model::splitParameterItems(text)) {
        if (item.hasValue && item.key == key) {
            if (found)
                throw model::Error("parameter '" + std::string(key) + "' is given twice",
                                   model::ErrorContext::inFile({}, std::string(key)));
            found = true;
            value = std::string(item.value);
            while (!value.empty() && value.back() == ' ')
                value.pop_back();
            continue;
        }
        if (!rest.empty())
            rest += ',';
        rest += item.item;
    }
    return rest;
}

} // namespace

const std::vector<model::ParameterDescriptor>& ClusterRunRequest::runParameters() {
    static const std::vector<model::ParameterDescriptor> declarations{
        {"molecules", "Group atoms into molecules", model::ParameterType::Bool, "false", 0, 0, true,
         "", "Cluster the centres of mass of the molecules given by the mol column."},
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
                           model::ErrorContext::inFile({}, "name", std::string(name)));
}

ClusterRunRequest ClusterRunRequest::parse(std::string_view spec) {
    const std::size_t colon = spec.find(':');
    const std::string kind(spec.substr(0, colon));
    ClusterRunRequest request;
    request.criterion = &CriterionRegistry::instance().get(kind);
    const std::string_view text =
        colon == std::string_view::npos ? std::string_view{} : spec.substr(colon + 1);

    bool named = false, grouped = false;
    std::string name, molecules;
    std::string rest = extract(text, "name", name, named);
    rest = extract(rest, "molecules", molecules, grouped);
    request.name = named ? name : kind;
    checkName(request.name);
    if (grouped)
        request.molecules = model::parseParameters(runParameters(), "molecules=" + molecules, kind)
                                .flag("molecules");
    try {
        request.values = request.criterion->parse(rest);
    } catch (const model::Error& error) {
        // The criterion lists its own keys; the run-level ones are valid too.
        if (error.message().find("valid keys:") == std::string::npos)
            throw;
        throw model::Error(error.message() + ", name, molecules", error.context());
    }
    return request;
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
