#include "model/RunSpecSweep.h"

#include "model/data/Error.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <type_traits>

namespace coalesce::model {
namespace {

// A count within this share of a step above a whole number is that number: (1.7 - 1.3) / 0.05
// is 7.999999999999998 in doubles, and 1.7 is meant to be the last value.
constexpr double kStepTolerance = 1e-6;
// Decimals beyond these are noise of the double format, not what a user wrote.
constexpr int kMaxDecimals = 15;

struct SweepError {
    const RunSpec& spec;
    const RunSpecItem& item;

    [[noreturn]] void raise(const std::string& why, ErrorKind kind) const {
        throw Error("run spec '" + spec.text() + "': the sweep " + item.key + "=" + item.value +
                        " " + why,
                    ErrorContext::inFile({}, item.key, item.value), kind);
    }
};

template <typename Number> std::optional<Number> number(std::string_view text) {
    Number value{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size())
        return std::nullopt;
    if constexpr (std::is_floating_point_v<Number>)
        if (!std::isfinite(value))
            return std::nullopt;
    return value;
}

// The decimals `text` (a number as written) is precise to: "1.35" 2, "5e-3" 3, "2" 0.
int decimalsOf(std::string_view text) {
    const std::size_t exponentAt = text.find_first_of("eE");
    const std::string_view mantissa = text.substr(0, exponentAt);
    const std::size_t point = mantissa.find('.');
    int decimals = point == std::string_view::npos ? 0 : int(mantissa.size() - point - 1);
    if (exponentAt != std::string_view::npos) {
        std::string_view exponent = text.substr(exponentAt + 1);
        if (!exponent.empty() && exponent.front() == '+')
            exponent.remove_prefix(1);
        decimals -= number<int>(exponent).value_or(0);
    }
    return std::clamp(decimals, 0, kMaxDecimals);
}

// `value` rounded to `decimals` places without trailing zeros: "1.35", "2", never "-0".
std::string canonical(double value, int decimals) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    std::string text(buffer);
    if (text.find('.') != std::string::npos) {
        text.erase(text.find_last_not_of('0') + 1);
        if (text.back() == '.')
            text.pop_back();
    }
    return text == "-0" ? "0" : text;
}

std::vector<std::string> realValues(const SweepError& error, std::string_view from,
                                    std::string_view to, std::string_view step) {
    const std::optional<double> a = number<double>(from), b = number<double>(to),
                                s = number<double>(step);
    if (!a || !b || !s)
        error.raise("needs numbers A:B:STEP", ErrorKind::Malformed);
    if (!(*s > 0.0))
        error.raise("needs a step above 0", ErrorKind::OutOfRange);
    if (*b < *a)
        error.raise("ends below its start", ErrorKind::OutOfRange);
    const double steps = (*b - *a) / *s + kStepTolerance;
    if (!(steps < double(RunSpecSweep::kMaxRuns)))
        error.raise("has more than " + std::to_string(RunSpecSweep::kMaxRuns) + " values",
                    ErrorKind::OutOfRange);
    const int decimals = std::max({decimalsOf(from), decimalsOf(to), decimalsOf(step)});
    std::vector<std::string> values;
    for (std::size_t i = 0; i <= std::size_t(std::floor(steps)); ++i) {
        values.push_back(canonical(*a + double(i) * *s, decimals));
        // Two runs of one value would share one name (and output folder).
        if (i > 0 && values[i] == values[i - 1])
            error.raise("has a step finer than its values can be written (" + values[i] + " twice)",
                        ErrorKind::OutOfRange);
    }
    return values;
}

std::vector<std::string> integerValues(const SweepError& error, std::string_view from,
                                       std::string_view to, std::optional<std::string_view> step) {
    const std::optional<std::int64_t> a = number<std::int64_t>(from), b = number<std::int64_t>(to),
                                      s = step ? number<std::int64_t>(*step) : 1;
    if (!a || !b || !s)
        error.raise("needs whole numbers A:B or A:B:STEP", ErrorKind::Malformed);
    if (*s <= 0)
        error.raise("needs a step above 0", ErrorKind::OutOfRange);
    if (*b < *a)
        error.raise("ends below its start", ErrorKind::OutOfRange);
    // In doubles: the difference of two extreme int64 values overflows.
    if ((double(*b) - double(*a)) / double(*s) >= double(RunSpecSweep::kMaxRuns))
        error.raise("has more than " + std::to_string(RunSpecSweep::kMaxRuns) + " values",
                    ErrorKind::OutOfRange);
    // Counted in unsigned steps: a value past B may not fit std::int64_t (B near its maximum).
    const std::uint64_t span = std::uint64_t(*b) - std::uint64_t(*a);
    std::vector<std::string> values;
    for (std::uint64_t i = 0; i <= span / std::uint64_t(*s); ++i)
        values.push_back(std::to_string(std::int64_t(std::uint64_t(*a) + i * std::uint64_t(*s))));
    return values;
}

std::vector<std::string_view> fieldsOf(std::string_view range) {
    std::vector<std::string_view> fields;
    for (std::size_t start = 0;;) {
        const std::size_t colon = range.find(':', start);
        fields.push_back(range.substr(start, colon - start));
        if (colon == std::string_view::npos)
            return fields;
        start = colon + 1;
    }
}

} // namespace

bool RunSpecSweep::isRange(std::string_view value) {
    return value.find(':') != std::string_view::npos;
}

RunSpecSweep::RunSpecSweep(RunSpec spec, const ScaleOf& scaleOf) : spec_(std::move(spec)) {
    for (const RunSpecItem& item : spec_.items()) {
        if (!item.hasValue || !isRange(item.value))
            continue;
        const SweepError error{spec_, item};
        if (axes_.size() == kMaxAxes)
            error.raise("is one too many: a spec sweeps at most " + std::to_string(kMaxAxes) +
                            " parameters",
                        ErrorKind::Malformed);
        const std::vector<std::string_view> fields = fieldsOf(item.value);
        if (fields.size() > 3)
            error.raise("needs A:B:STEP", ErrorKind::Malformed);
        std::vector<std::string> values;
        if (scaleOf(item.key) == Scale::Integer)
            values = integerValues(error, fields[0], fields[1],
                                   fields.size() == 3 ? std::optional(fields[2]) : std::nullopt);
        else if (fields.size() == 3)
            values = realValues(error, fields[0], fields[1], fields[2]);
        else
            error.raise("needs a step: A:B:STEP", ErrorKind::Malformed);
        axes_.push_back({item.key, item.value, std::move(values)});
        if (runCount() > kMaxRuns)
            error.raise("makes more than " + std::to_string(kMaxRuns) + " runs in all",
                        ErrorKind::OutOfRange);
    }
}

std::size_t RunSpecSweep::runCount() const {
    std::size_t count = 1;
    for (const SweepAxis& axis : axes_)
        count *= axis.values.size();
    return count;
}

std::vector<RunSpec> RunSpecSweep::runs() const {
    if (!sweeps())
        return {spec_};
    const std::string prefix = spec_.find("name").value_or(spec_.kind());
    std::vector<RunSpec> runs;
    std::vector<std::size_t> at(axes_.size(), 0); // the point's index along each axis
    for (std::size_t r = 0; r < runCount(); ++r) {
        RunSpec run = spec_;
        std::vector<std::pair<std::string, std::string>> point;
        for (std::size_t a = 0; a < axes_.size(); ++a) {
            point.emplace_back(axes_[a].key, axes_[a].values[at[a]]);
            run.set(axes_[a].key, axes_[a].values[at[a]]);
        }
        run.set("name", runName(prefix, point));
        runs.push_back(std::move(run));
        // The last axis turns fastest.
        for (std::size_t a = axes_.size(); a-- > 0;) {
            if (++at[a] < axes_[a].values.size())
                break;
            at[a] = 0;
        }
    }
    return runs;
}

std::string RunSpecSweep::runName(std::string_view prefix,
                                  const std::vector<std::pair<std::string, std::string>>& point) {
    std::string name(prefix);
    for (const auto& [key, value] : point)
        name += "-" + key + "_" + value;
    return name;
}

} // namespace coalesce::model
