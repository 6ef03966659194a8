#pragma once
// The grammar of a run spec, "kind:key=value,...,name=NAME": one criterion run as the CLI
// takes it, the criteria panel writes it and sessions store it. Splits, edits and formats
// specs; gives no key a meaning (algorithms::ClusterRunRequest does). Plain value.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace coalesce::model {

struct RunSpecItem {
    std::string key;
    std::string value;
    // False for an item without '=': kept so that the parameter parser, which knows the
    // valid keys, reports it with them.
    bool hasValue = true;

    bool operator==(const RunSpecItem&) const = default;
};

class RunSpec {
public:
    // A spec of this kind and the items of `itemText` ("key=value,..."). Throws as parse().
    explicit RunSpec(std::string kind, std::string_view itemText = {});

    // Reads "kind:key=value,...": spaces around the kind, keys and values are dropped, empty
    // items (",,", a trailing ',') skipped, and "kind" alone is a spec without items. Throws
    // Error naming the spec and the item: Malformed when the kind is missing, Duplicate when
    // a key is given twice.
    static RunSpec parse(std::string_view text);

    const std::string& kind() const { return kind_; }
    const std::vector<RunSpecItem>& items() const { return items_; }
    // The value of `key`; nullopt when the spec has no "key=..." item.
    std::optional<std::string> find(std::string_view key) const;
    // Replaces the value of `key` where it stands, else appends "key=value".
    void set(std::string_view key, std::string value);
    // Removes "key=..." and returns its value; nullopt when there was none.
    std::optional<std::string> take(std::string_view key);
    // Appends the items of `itemText`; throws as parse() on a key the spec has already.
    void append(std::string_view itemText);

    // The items alone, "key=value,...", in their order.
    std::string itemText() const;
    // "kind:key=value,...", which parse() reads back as this spec.
    std::string text() const;

private:
    std::vector<RunSpecItem>::iterator position(std::string_view key);
    // Appends the items of `itemText`; `wholeSpec` is the text error messages name.
    void add(std::string_view itemText, std::string_view wholeSpec);
    std::string kind_;
    std::vector<RunSpecItem> items_;
};

} // namespace coalesce::model
