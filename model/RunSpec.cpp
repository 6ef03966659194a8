#include "model/RunSpec.h"

#include "model/Parameters.h"
#include "model/data/Error.h"

#include <algorithm>

namespace coalesce::model {
namespace {

std::string_view trimmed(std::string_view s) {
    const auto space = [](char c) { return c == ' ' || c == '\t'; };
    while (!s.empty() && space(s.front()))
        s.remove_prefix(1);
    while (!s.empty() && space(s.back()))
        s.remove_suffix(1);
    return s;
}

std::string quoted(std::string_view spec) {
    return "run spec '" + std::string(spec) + "'";
}

} // namespace

RunSpec::RunSpec(std::string kind, std::string_view itemText) : kind_(trimmed(kind)) {
    // A kind holding '=' or ',' is items whose "kind:" was forgotten, not a kind.
    if (kind_.empty() || kind_.find_first_of("=,") != std::string::npos)
        throw Error(quoted(kind + (itemText.empty() ? "" : ":") + std::string(itemText)) +
                        " names no criterion kind before ':'",
                    ErrorContext::inFile({}, "criterion", kind_), ErrorKind::Malformed);
    add(itemText, kind + ":" + std::string(itemText));
}

RunSpec RunSpec::parse(std::string_view text) {
    const std::size_t colon = text.find(':');
    return RunSpec(std::string(text.substr(0, colon)),
                   colon == std::string_view::npos ? std::string_view{} : text.substr(colon + 1));
}

std::vector<RunSpecItem>::iterator RunSpec::position(std::string_view key) {
    return std::find_if(items_.begin(), items_.end(), [key](const RunSpecItem& item) {
        return item.hasValue && item.key == key;
    });
}

std::optional<std::string> RunSpec::find(std::string_view key) const {
    for (const RunSpecItem& item : items_)
        if (item.hasValue && item.key == key)
            return item.value;
    return std::nullopt;
}

void RunSpec::set(std::string_view key, std::string value) {
    if (const auto it = position(key); it != items_.end())
        it->value = std::move(value);
    else
        items_.push_back({std::string(key), std::move(value)});
}

std::optional<std::string> RunSpec::take(std::string_view key) {
    const auto it = position(key);
    if (it == items_.end())
        return std::nullopt;
    std::string value = std::move(it->value);
    items_.erase(it);
    return value;
}

void RunSpec::append(std::string_view itemText) {
    add(itemText, text() + "," + std::string(itemText));
}

void RunSpec::add(std::string_view itemText, std::string_view wholeSpec) {
    for (const ParameterItem& item : splitParameterItems(itemText)) {
        if (item.item.empty())
            continue;
        if (item.hasValue && find(item.key))
            throw Error(quoted(wholeSpec) + ": parameter '" + std::string(item.key) +
                            "' is given twice",
                        ErrorContext::inFile({}, std::string(item.key), std::string(item.item)),
                        ErrorKind::Duplicate);
        items_.push_back({std::string(item.key), std::string(trimmed(item.value)), item.hasValue});
    }
}

std::string RunSpec::itemText() const {
    std::string out;
    for (const RunSpecItem& item : items_) {
        if (!out.empty())
            out += ',';
        out += item.hasValue ? item.key + "=" + item.value : item.key;
    }
    return out;
}

std::string RunSpec::text() const {
    return kind_ + ":" + itemText();
}

} // namespace coalesce::model
