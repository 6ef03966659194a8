#pragma once
// The sweep grammar of a run spec (ARCHITECTURE.md §5): an item "key=A:B:STEP" (A to B
// inclusive in steps of STEP) or, for an integer parameter, "key=A:B" (step 1) asks for one
// run per value; with two swept keys, one per pair. Gives no key a meaning: the caller says
// which keys count in integers (algorithms::ClusterRunRequest::expand, from the criterion's
// descriptors). Values are canonical text ("1.35", never "1.3500000000000001"), so a swept run
// is exactly the run its spec names alone. Plain value.

#include "model/RunSpec.h"

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace coalesce::model {

// One swept key: its range as written and the values it takes, in order.
struct SweepAxis {
    std::string key;
    std::string range;               // "A:B:STEP" or "A:B"
    std::vector<std::string> values; // canonical, from A up to B
};

class RunSpecSweep {
public:
    static constexpr std::size_t kMaxAxes = 2;
    static constexpr std::size_t kMaxRuns = 1000;

    enum class Scale { Real, Integer };
    // The scale of a swept key; may throw Error for a key that cannot be swept.
    using ScaleOf = std::function<Scale(std::string_view key)>;

    // Whether an item's value is a range (holds ':').
    static bool isRange(std::string_view value);

    // The axes of `spec`, in item order. Throws Error naming the spec and the item: Malformed
    // for a bound or step that is no number of its scale, a real range without a step or more
    // than kMaxAxes swept keys; OutOfRange for a step not above 0, B below A, more than
    // kMaxRuns runs in all or a real step so fine that two values read alike.
    RunSpecSweep(RunSpec spec, const ScaleOf& scaleOf);

    bool sweeps() const { return !axes_.empty(); }
    const std::vector<SweepAxis>& axes() const { return axes_; }
    std::size_t runCount() const;
    // One spec per run, the first axis outermost: each swept item holds one value, and the
    // name is PREFIX-KEY_VALUE[-KEY_VALUE] with PREFIX the spec's name= (default its kind),
    // e.g. "geometric-cutoff_1.35-neighbours_4". A spec that sweeps nothing is its one run.
    std::vector<RunSpec> runs() const;

    // The run name of `prefix` at these (key, value) pairs.
    static std::string runName(std::string_view prefix,
                               const std::vector<std::pair<std::string, std::string>>& point);

private:
    RunSpec spec_;
    std::vector<SweepAxis> axes_;
};

} // namespace coalesce::model
