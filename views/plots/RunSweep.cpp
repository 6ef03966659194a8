#include "views/plots/RunSweep.h"

#include <charconv>
#include <map>

namespace coalesce::views {
namespace {

// "key=value,..." into its entries; an item without '=' has an empty value.
std::map<std::string, std::string> entriesOf(const std::string& text) {
    std::map<std::string, std::string> entries;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find(',', start);
        if (end == std::string::npos)
            end = text.size();
        const std::string item = text.substr(start, end - start);
        const std::size_t equals = item.find('=');
        if (!item.empty())
            entries[item.substr(0, equals)] =
                equals == std::string::npos ? std::string() : item.substr(equals + 1);
        start = end + 1;
    }
    return entries;
}

std::optional<double> numberOf(const std::string& text) {
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || text.empty())
        return std::nullopt;
    return value;
}

} // namespace

std::optional<RunSweep> findRunSweep(const std::vector<const model::ClusterRunInfo*>& runs) {
    if (runs.size() < 2)
        return std::nullopt;
    std::vector<std::map<std::string, std::string>> entries;
    for (const model::ClusterRunInfo* run : runs) {
        if (run->kind != runs.front()->kind || run->molecules != runs.front()->molecules)
            return std::nullopt;
        entries.push_back(entriesOf(run->parameters));
    }
    std::optional<std::string> swept;
    for (const auto& [key, value] : entries.front()) {
        for (const auto& other : entries) {
            const auto it = other.find(key);
            if (it == other.end())
                return std::nullopt;
            if (it->second != value) {
                if (swept && *swept != key)
                    return std::nullopt;
                swept = key;
            }
        }
    }
    for (const auto& other : entries)
        if (other.size() != entries.front().size())
            return std::nullopt;
    if (!swept)
        return std::nullopt;
    RunSweep sweep{*swept, {}};
    for (const auto& other : entries) {
        const std::optional<double> value = numberOf(other.at(*swept));
        if (!value)
            return std::nullopt;
        sweep.values.push_back(*value);
    }
    return sweep;
}

std::optional<std::string> parameterValue(const std::string& parameters, const std::string& key) {
    const auto entries = entriesOf(parameters);
    const auto it = entries.find(key);
    if (it == entries.end())
        return std::nullopt;
    return it->second;
}

} // namespace coalesce::views
