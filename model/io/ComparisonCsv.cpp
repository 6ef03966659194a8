#include "model/io/ComparisonCsv.h"

#include <charconv>
#include <type_traits>

namespace coalesce::model::io {
namespace {

std::string letter(std::size_t run) {
    if (run < 26)
        return std::string(1, char('a' + run));
    std::string name = std::to_string(run + 1);
    name.insert(name.begin(), 'r');
    return name;
}

template <typename Value> void appendRow(std::string& text, const std::vector<Value>& values) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i > 0)
            text += ',';
        if constexpr (std::is_floating_point_v<Value>)
            text += csvNumber(values[i]);
        else
            text += std::to_string(values[i]);
    }
}

std::string line(const std::vector<std::string>& fields) {
    std::string text;
    for (std::size_t i = 0; i < fields.size(); ++i)
        text += (i > 0 ? "," : "") + fields[i];
    return text + '\n';
}

} // namespace

std::string csvNumber(double value) {
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, end);
}

std::vector<std::string> comparisonFrameColumns(std::size_t runs) {
    std::vector<std::string> columns{"frame", "timestep"};
    for (const char* quantity : {"clusters_", "largest_"})
        for (std::size_t k = 0; k < runs; ++k)
            columns.push_back(quantity + letter(k));
    if (runs == 2)
        columns.push_back("ari");
    else
        for (std::size_t k = 0; k + 1 < runs; ++k)
            columns.push_back("ari_" + letter(k) + "_" + letter(k + 1));
    return columns;
}

std::string framesCsv(const RunComparison& comparison) {
    std::string text = line(comparisonFrameColumns(comparison.runNames.size()));
    for (const FrameComparison& f : comparison.frames) {
        text += std::to_string(f.frame) + ',' + std::to_string(f.timestep) + ',';
        appendRow(text, f.clusters);
        text += ',';
        appendRow(text, f.largest);
        text += ',';
        appendRow(text, f.adjustedRandIndex);
        text += '\n';
    }
    return text;
}

std::string matchesCsv(const RunComparison& comparison, std::size_t pair) {
    std::string text = "frame,cluster_a,cluster_b,shared,jaccard\n";
    for (const FrameComparison& f : comparison.frames)
        if (pair < f.matches.size())
            for (const ClusterMatch& m : f.matches[pair])
                text += std::to_string(f.frame) + ',' + std::to_string(m.clusterA) + ',' +
                        std::to_string(m.clusterB) + ',' + std::to_string(m.shared) + ',' +
                        csvNumber(m.jaccard) + '\n';
    return text;
}

} // namespace coalesce::model::io
