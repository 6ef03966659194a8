#pragma once
// Internal to LammpsDumpFormat.cpp: the hot loop over atom lines (numbers straight from the bytes
// into the frame's arrays), the split of a frame into runs for parallel parsing, and the
// duplicate-ID check.

#include "model/io/LammpsDumpHeader.h"

#include <algorithm>
#include <array>
#include <cfenv>
#include <charconv>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <map>
#include <thread>
#include <type_traits>
#include <unordered_set>
#include <vector>

namespace coalesce::model::io::lammps {

// ---------------------------------------------------------------------------------------------
// Types as one run of atom lines meets them; merged over runs into the frame's sorted names.

struct TypeKey {
    bool numeric = false;
    std::int64_t number = 0;
    std::string name; // for names (element column, LAMMPS type labels)

    // Numbers in numeric order, then names in name order.
    bool operator<(const TypeKey& other) const {
        if (numeric != other.numeric)
            return numeric;
        return numeric ? number < other.number : name < other.name;
    }
    bool operator==(const TypeKey& other) const {
        return numeric == other.numeric && number == other.number && name == other.name;
    }
};

// Small numbers (LAMMPS's usual 1, 2, 3 ...) through a direct table, the rest through maps,
// so a frame of many distinct types stays O(n log types).
class TypeTable {
public:
    std::uint32_t numeric(std::int64_t number) {
        if (number >= 0 && number < static_cast<std::int64_t>(direct_.size())) {
            std::uint32_t& slot = direct_[static_cast<std::size_t>(number)];
            if (slot == kNone)
                slot = add({true, number, {}});
            return slot;
        }
        const auto [it, added] = numbers_.try_emplace(number, kNone);
        if (added)
            it->second = add({true, number, {}});
        return it->second;
    }
    std::uint32_t named(std::string_view name) {
        // Rows of one type often come in runs.
        if (lastName_ != kNone && keys_[lastName_].name == name)
            return lastName_;
        auto it = names_.find(name);
        if (it == names_.end())
            it = names_.emplace(std::string(name), add({false, 0, std::string(name)})).first;
        return lastName_ = it->second;
    }
    const std::vector<TypeKey>& keys() const { return keys_; }

private:
    static constexpr std::uint32_t kNone = ~std::uint32_t(0);

    std::uint32_t add(TypeKey key) {
        keys_.push_back(std::move(key));
        return static_cast<std::uint32_t>(keys_.size() - 1);
    }

    std::array<std::uint32_t, 256> direct_ = [] {
        std::array<std::uint32_t, 256> table;
        table.fill(kNone);
        return table;
    }();
    std::map<std::int64_t, std::uint32_t> numbers_;
    std::map<std::string, std::uint32_t, std::less<>> names_;
    std::vector<TypeKey> keys_;
    std::uint32_t lastName_ = kNone;
};

// ---------------------------------------------------------------------------------------------
// Atom lines: the hot loop. Numbers go straight from the bytes into the frame's arrays.

// The error of a frame with fewer atom lines than announced: `lines` were found, and `line`
// is where the next one should have been.
[[noreturn]] inline void throwTooFewLines(const FrameHeader& header, const std::string& file,
                                          std::size_t lines, std::uint64_t line) {
    throw Error("NUMBER OF ATOMS is " + std::to_string(header.atomCount) +
                    " but the frame has only " + std::to_string(lines) + " atom lines (from " +
                    lineRef(file, header.columnsLine + 1) + ")",
                ErrorContext::atLine(file, static_cast<std::int64_t>(line), "NUMBER OF ATOMS"));
}

inline bool isDelimiter(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

// Powers of ten that are exact in a double.
constexpr std::array<double, 23> kExactPowersOf10{1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                                  1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                                  1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// A double as std::from_chars reads it (the same bits, the same end), faster for the short
// decimals MD engines write ("17.0873", "-1.2e-05"): with at most 19 digits forming a
// mantissa m <= 2^53 and a decimal exponent |e| <= 22, m and 10^|e| are exact doubles and one
// IEEE multiplication or division rounds correctly (Clinger's fast path, also fast_float's
// first step). Everything else goes to from_chars. Only valid while the rounding mode is
// round-to-nearest (the default), which the caller checks.
inline std::from_chars_result parseDouble(const char* p, const char* end, double& out) {
    const char* const start = p;
    const bool negative = p != end && *p == '-';
    p += negative;
    std::uint64_t mantissa = 0;
    int digits = 0;
    int exponent = 0;
    const char* const mantissaStart = p;
    for (; p != end && static_cast<unsigned>(*p - '0') < 10; ++p, ++digits)
        mantissa = mantissa * 10 + static_cast<unsigned>(*p - '0');
    if (p != end && *p == '.') {
        const char* const fraction = ++p;
        for (; p != end && static_cast<unsigned>(*p - '0') < 10; ++p)
            mantissa = mantissa * 10 + static_cast<unsigned>(*p - '0');
        digits += static_cast<int>(p - fraction);
        exponent = -static_cast<int>(p - fraction);
    }
    bool simple = digits > 0 && digits <= 19 && mantissa <= (std::uint64_t(1) << 53);
    if (simple && p != end && (*p == 'e' || *p == 'E')) {
        const char* q = p + 1;
        const bool negativeExponent = q != end && *q == '-';
        q += q != end && (*q == '-' || *q == '+');
        int value = 0;
        const char* const exponentStart = q;
        for (; q != end && static_cast<unsigned>(*q - '0') < 10 && value < 1000; ++q)
            value = value * 10 + (*q - '0');
        simple = q != exponentStart && (q == end || static_cast<unsigned>(*q - '0') >= 10);
        exponent += negativeExponent ? -value : value;
        p = q;
    }
    if (!simple || exponent < -22 || exponent > 22 || p == mantissaStart)
        return std::from_chars(start, end, out);
    double value = static_cast<double>(mantissa);
    value = exponent < 0 ? value / kExactPowersOf10[-exponent] : value * kExactPowersOf10[exponent];
    out = negative ? -value : value;
    return {p, std::errc()};
}

// Parses one number token at p; nullptr when the token is not wholly a number of type T.
// `fast`: doubles may take parseDouble's fast path.
template <typename T>
inline const char* number(const char* p, const char* end, T& out, bool fast = false) {
    if (*p == '+') { // from_chars takes no '+', LAMMPS's %g never writes one; accept it anyway
        ++p;
        if (p == end || *p == '-' || *p == '+')
            return nullptr;
    }
    std::from_chars_result result;
    if constexpr (std::is_same_v<T, double>)
        result = fast ? parseDouble(p, end, out) : std::from_chars(p, end, out);
    else
        result = std::from_chars(p, end, out);
    const auto [ptr, ec] = result;
    if (ec != std::errc() || (ptr != end && !isDelimiter(*ptr)))
        return nullptr;
    return ptr;
}

// Extra columns are float, enough for colouring and tables; what exceeds float's range
// becomes infinity (not undefined behaviour), tiny values become 0 as in any float.
inline float narrowed(double value) {
    constexpr double kMax = std::numeric_limits<float>::max();
    if (value > kMax)
        return std::numeric_limits<float>::infinity();
    if (value < -kMax)
        return -std::numeric_limits<float>::infinity();
    return static_cast<float>(value);
}

inline const char* tokenEnd(const char* p, const char* end) {
    while (p != end && !isDelimiter(*p))
        ++p;
    return p;
}

struct Output {
    std::int64_t* ids = nullptr;
    glm::dvec3* positions = nullptr;
    glm::dvec3* velocities = nullptr;
    std::int64_t* molecules = nullptr;
    glm::ivec3* images = nullptr;
    std::uint32_t* types = nullptr;
    std::vector<float*> floats;
};

// One contiguous run of atom lines: [first, first + count) of the frame.
struct Run {
    const char* begin = nullptr;
    const char* end = nullptr;
    std::size_t first = 0;
    std::size_t count = 0;
    std::uint64_t firstLine = 0;
    bool last = false; // the frame's last run: what follows its lines must be blank
};

class AtomParser {
public:
    AtomParser(const Layout& layout, const FrameHeader& header, const Output& out,
               const std::string& file)
        : layout_(layout), header_(header), out_(out), file_(file) {}

    void parse(const Run& run, TypeTable& types) const {
        // Rounding modes are per thread; someone may have left another one set.
        const bool fast = std::fegetround() == FE_TONEAREST;
        const char* p = run.begin;
        const char* const end = run.end;
        for (std::size_t i = run.first; i < run.first + run.count; ++i) {
            const std::uint64_t line = run.firstLine + (i - run.first);
            if (p == end)
                throwTooFewLines(header_, file_, i, line);
            const char* const lineBegin = p;
            for (const Column& column : layout_.columns) {
                while (p != end && (*p == ' ' || *p == '\t'))
                    ++p;
                if (p == end || *p == '\n' || *p == '\r')
                    throwMissing(column, lineBegin, end, i, line);
                const char* next = nullptr;
                switch (column.role) {
                case Role::Id:
                    next = number(p, end, out_.ids[i]);
                    break;
                case Role::Molecule:
                    next = number(p, end, out_.molecules[i]);
                    break;
                case Role::Image:
                    next = number(p, end, out_.images[i][column.axis]);
                    break;
                case Role::Position:
                    next = finite(p, end, out_.positions[i][column.axis], column, line, fast);
                    break;
                case Role::Velocity:
                    next = finite(p, end, out_.velocities[i][column.axis], column, line, fast);
                    break;
                case Role::Float: {
                    double value = 0.0;
                    next = number(p, end, value, fast);
                    out_.floats[column.floatIndex][i] = narrowed(value);
                    break;
                }
                case Role::Type: {
                    std::int64_t value = 0;
                    next = number(p, end, value);
                    if (next) {
                        out_.types[i] = types.numeric(value);
                    } else {
                        // LAMMPS type labels (never starting with a digit or sign) are names.
                        const char c = *p;
                        if ((c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.')
                            break;
                        next = tokenEnd(p, end);
                        out_.types[i] = types.named(std::string_view(p, next - p));
                    }
                    break;
                }
                case Role::Element:
                    next = tokenEnd(p, end);
                    out_.types[i] = types.named(std::string_view(p, next - p));
                    break;
                case Role::Skip:
                    next = tokenEnd(p, end);
                    break;
                }
                if (!next)
                    throwBadValue(column, p, end, i, line);
                p = next;
            }
            while (p != end && (*p == ' ' || *p == '\t' || *p == '\r'))
                ++p;
            if (p != end) {
                if (*p != '\n')
                    throw Error("has more values than the " +
                                    std::to_string(layout_.columns.size()) +
                                    " columns ITEM: ATOMS names",
                                ErrorContext::atLine(file_, static_cast<std::int64_t>(line), "",
                                                     std::string(p, tokenEnd(p, end))));
                ++p;
            }
            if (layout_.rowIds)
                out_.ids[i] = static_cast<std::int64_t>(i) + 1;
            if (layout_.singleType)
                out_.types[i] = types.numeric(1);
        }
        if (run.last)
            checkRestIsBlank(p, end, run.firstLine + run.count);
        if (layout_.coordinates == Coordinates::Scaled ||
            layout_.coordinates == Coordinates::ScaledUnwrapped)
            for (std::size_t i = run.first; i < run.first + run.count; ++i)
                out_.positions[i] = header_.box.toCartesian(out_.positions[i]);
        // Unwrapped coordinates stay as written: wrapping them is the Box's job.
    }

private:
    const char* finite(const char* p, const char* end, double& out, const Column& column,
                       std::uint64_t line, bool fast) const {
        const char* next = number(p, end, out, fast);
        if (next && !std::isfinite(out))
            throw Error("is not finite",
                        ErrorContext::atLine(file_, static_cast<std::int64_t>(line), column.name,
                                             std::string(p, next - p)));
        return next;
    }

    static bool startsItem(const char* p, const char* end) {
        return std::string_view(p, std::min<std::size_t>(kItem.size(), end - p)) == kItem;
    }

    [[noreturn]] void throwMissing(const Column& column, const char* lineBegin, const char* end,
                                   std::size_t atom, std::uint64_t line) const {
        if (&column == &layout_.columns.front())
            throw Error("is blank where atom line " + std::to_string(atom + 1) + " of " +
                            std::to_string(header_.atomCount) + " was expected",
                        ErrorContext::atLine(file_, static_cast<std::int64_t>(line)));
        if (startsItem(lineBegin, end))
            throwTooFewLines(header_, file_, atom, line);
        throw Error("is missing: the line has fewer values than the " +
                        std::to_string(layout_.columns.size()) + " columns ITEM: ATOMS names",
                    ErrorContext::atLine(file_, static_cast<std::int64_t>(line), column.name));
    }

    [[noreturn]] void throwBadValue(const Column& column, const char* p, const char* end,
                                    std::size_t atom, std::uint64_t line) const {
        if (startsItem(p, end))
            throwTooFewLines(header_, file_, atom, line);
        const char* stop = tokenEnd(p, end);
        std::string what;
        switch (column.role) {
        case Role::Id:
        case Role::Molecule:
        case Role::Type:
            what = "is not an integer";
            break;
        case Role::Image:
            what = "is not an image flag (an integer)";
            break;
        default:
            what = "is not a number";
            break;
        }
        throw Error(what, ErrorContext::atLine(file_, static_cast<std::int64_t>(line), column.name,
                                               std::string(p, stop)));
    }

    void checkRestIsBlank(const char* p, const char* end, std::uint64_t line) const {
        for (; p != end; ++p) {
            if (*p == '\n')
                ++line;
            else if (!isBlank(*p))
                throw Error("the frame has more atom lines than NUMBER OF ATOMS (" +
                                std::to_string(header_.atomCount) + ", " +
                                lineRef(file_, header_.atomCountLine) + ")",
                            ErrorContext::atLine(file_, static_cast<std::int64_t>(line),
                                                 "NUMBER OF ATOMS",
                                                 std::string(p, tokenEnd(p, end))));
        }
    }

    const Layout& layout_;
    const FrameHeader& header_;
    const Output& out_;
    const std::string& file_;
};

// Splits the atom lines into up to `threads` runs of whole lines, each at least `minBytes`
// long; line numbers and particle indices of every run are exact, found by counting line ends.
inline std::vector<Run> splitIntoRuns(const char* begin, const char* end, std::size_t atoms,
                                      std::uint64_t firstLine, unsigned threads,
                                      std::size_t minBytes) {
    const std::size_t bytes = static_cast<std::size_t>(end - begin);
    std::size_t wanted = threads;
    if (minBytes > 0)
        wanted = std::min<std::size_t>(wanted, std::max<std::size_t>(1, bytes / minBytes));
    wanted = std::max<std::size_t>(1, std::min(wanted, atoms));

    std::vector<Run> runs{Run{begin, end, 0, atoms, firstLine, true}};
    const char* start = begin;
    std::size_t linesBefore = 0;
    for (std::size_t k = 1; k < wanted; ++k) {
        const char* target = std::max(start, begin + bytes * k / wanted);
        const void* newline = std::memchr(target, '\n', static_cast<std::size_t>(end - target));
        if (!newline)
            break;
        const char* split = static_cast<const char*>(newline) + 1;
        const std::size_t lines = static_cast<std::size_t>(std::count(start, split, '\n'));
        if (linesBefore + lines >= atoms)
            break; // more lines than atoms: one run reports exactly where it goes wrong
        Run& previous = runs.back();
        previous.end = split;
        previous.count = lines;
        previous.last = false;
        linesBefore += lines;
        runs.push_back(
            Run{split, end, linesBefore, atoms - linesBefore, firstLine + linesBefore, true});
        start = split;
    }
    return runs;
}

// Throws Error at the second line of the first ID that appears twice.
inline void checkUniqueIds(const std::vector<std::int64_t>& ids, std::uint64_t firstLine,
                           const std::string& file) {
    if (ids.empty())
        return;
    const auto [lowest, highest] = std::minmax_element(ids.begin(), ids.end());
    const std::uint64_t span =
        static_cast<std::uint64_t>(*highest) - static_cast<std::uint64_t>(*lowest);
    std::size_t duplicate = ids.size();
    if (span < 8 * static_cast<std::uint64_t>(ids.size()) + 64) {
        // Dense IDs (the usual 1..N): a bitmap, a few ns per atom.
        std::vector<std::uint64_t> seen(span / 64 + 1);
        for (std::size_t i = 0; i < ids.size(); ++i) {
            const std::uint64_t bit =
                static_cast<std::uint64_t>(ids[i]) - static_cast<std::uint64_t>(*lowest);
            std::uint64_t& word = seen[bit / 64];
            const std::uint64_t mask = std::uint64_t(1) << (bit % 64);
            if (word & mask) {
                duplicate = i;
                break;
            }
            word |= mask;
        }
    } else {
        std::vector<std::size_t> order(ids.size());
        for (std::size_t i = 0; i < order.size(); ++i)
            order[i] = i;
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return ids[a] < ids[b]; });
        for (std::size_t k = 1; k < order.size(); ++k)
            if (ids[order[k]] == ids[order[k - 1]])
                duplicate = std::min(duplicate, order[k]);
    }
    if (duplicate == ids.size())
        return;
    const std::size_t first =
        static_cast<std::size_t>(std::find(ids.begin(), ids.end(), ids[duplicate]) - ids.begin());
    throw Error("appears twice in one frame (first at " + lineRef(file, firstLine + first) + ")",
                ErrorContext::atLine(file, static_cast<std::int64_t>(firstLine + duplicate), "id",
                                     std::to_string(ids[duplicate])));
}

} // namespace coalesce::model::io::lammps
