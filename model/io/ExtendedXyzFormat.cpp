#include "model/io/ExtendedXyzFormat.h"

#include "model/data/ParticleShapes.h"
#include "model/io/TextFrameScanner.h"
#include "model/io/TextParsing.h"
#include "model/io/TypeNameTable.h"

#include <algorithm>
#include <array>
#include <optional>
#include <vector>

namespace coalesce::model::io {
namespace {

char lower(char c) {
    return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c;
}

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(),
                                              [](char x, char y) { return lower(x) == lower(y); });
}

// One key=value pair (or a bare word) of an extended XYZ comment line.
struct KeyValue {
    std::string_view key;
    std::string value;         // unquoted, escapes resolved
    bool assigned = false;     // false for a bare word such as "Lattice" in free text
    bool unterminated = false; // an opening quote without its closing one
};

// Splits a comment line into pairs. Never fails: a plain XYZ comment is free text, so
// problems only matter once a key that Coalesce uses turns out to be affected.
std::vector<KeyValue> parseKeyValues(std::string_view text) {
    std::vector<KeyValue> pairs;
    std::size_t i = 0;
    const auto skipBlanks = [&] {
        while (i < text.size() && isBlank(text[i]))
            ++i;
    };
    while (true) {
        skipBlanks();
        if (i >= text.size())
            break;
        const std::size_t keyStart = i;
        while (i < text.size() && !isBlank(text[i]) && text[i] != '=')
            ++i;
        KeyValue pair;
        pair.key = text.substr(keyStart, i - keyStart);
        skipBlanks();
        if (i < text.size() && text[i] == '=') {
            pair.assigned = true;
            ++i;
            skipBlanks();
            const char open = i < text.size() ? text[i] : '\0';
            const char close = open == '{' ? '}' : open;
            if (open == '"' || open == '\'' || open == '{') {
                ++i;
                while (i < text.size() && text[i] != close) {
                    if (text[i] == '\\' && i + 1 < text.size())
                        ++i; // \" and \\ stand for the character itself
                    pair.value += text[i++];
                }
                pair.unterminated = i >= text.size();
                ++i;
            } else {
                while (i < text.size() && !isBlank(text[i]))
                    pair.value += text[i++];
            }
        }
        pairs.push_back(std::move(pair));
    }
    return pairs;
}

const KeyValue* find(const std::vector<KeyValue>& pairs, std::string_view key) {
    for (const KeyValue& pair : pairs)
        if (pair.assigned && equalsIgnoringCase(pair.key, key))
            return &pair;
    return nullptr;
}

std::optional<std::int64_t> timestepOf(const std::vector<KeyValue>& pairs) {
    for (std::string_view key : {"Timestep", "step", "Time"}) {
        std::int64_t value = 0;
        if (const KeyValue* pair = find(pairs, key); pair && parseWholeNumber(pair->value, value))
            return value;
    }
    return std::nullopt;
}

// The numbers of a value such as Lattice="1 0 0 0 1 0 0 0 1" (commas and brackets of
// the newer array syntax are accepted as separators).
std::vector<double> numbersOf(const KeyValue& pair, std::size_t expected,
                              const ErrorContext& where) {
    ErrorContext context = where;
    context.field = std::string(pair.key);
    context.value = pair.value;
    if (pair.unterminated)
        throw Error("has an opening quote without a closing one", context);
    std::string separated = pair.value;
    std::replace_if(
        separated.begin(), separated.end(), [](char c) { return c == ',' || c == '[' || c == ']'; },
        ' ');
    std::vector<double> numbers;
    std::string_view rest = separated;
    for (std::string_view token = nextToken(rest); !token.empty(); token = nextToken(rest))
        numbers.push_back(requireFinite(token, context));
    if (numbers.size() != expected)
        throw Error("has " + std::to_string(numbers.size()) + " numbers, " +
                        std::to_string(expected) + " expected",
                    context);
    return numbers;
}

bool parseLogical(std::string_view token, bool& out) {
    for (std::string_view yes : {"T", "True", "1"})
        if (equalsIgnoringCase(token, yes))
            return out = true, true;
    for (std::string_view no : {"F", "False", "0"})
        if (equalsIgnoringCase(token, no))
            return out = false, true;
    return false;
}

Box boxOf(const std::vector<KeyValue>& pairs, const ErrorContext& where) {
    const KeyValue* lattice = find(pairs, "Lattice");
    // Periodicity needs a cell: without a Lattice, pbc= is ignored.
    if (!lattice)
        return Box();
    const std::vector<double> v = numbersOf(*lattice, 9, where);
    const glm::dmat3 cell(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
    glm::dvec3 origin(0.0);
    if (const KeyValue* o = find(pairs, "Origin")) {
        const std::vector<double> p = numbersOf(*o, 3, where);
        origin = {p[0], p[1], p[2]};
    }
    std::array<bool, 3> periodic{true, true, true};
    if (const KeyValue* pbc = find(pairs, "pbc")) {
        ErrorContext context = where;
        context.field = "pbc";
        context.value = pbc->value;
        std::string_view rest = pbc->value;
        for (bool& axis : periodic)
            if (!parseLogical(nextToken(rest), axis))
                throw Error("must be three of T / F", context);
        if (!nextToken(rest).empty() || pbc->unterminated)
            throw Error("must be three of T / F", context);
    }
    const Box box(origin, cell, periodic);
    if (box.isEmpty() && (periodic[0] || periodic[1] || periodic[2])) {
        ErrorContext context = where;
        context.field = "Lattice";
        context.value = lattice->value;
        throw Error("spans no volume, so it cannot be periodic", context);
    }
    return box;
}

// OpenBabel's periodic box extension (its "exyz" format, written for ORCA): "%PBC" in the
// comment line announces, after the rows and usually a blank line, the lines
// "Vector1 ax ay az", "Vector2 ...", "Vector3 ..." (the cell vectors) and "Offset ox oy oz"
// (the cell's origin).
constexpr std::string_view kPbcMarker = "%PBC";
constexpr std::array<std::string_view, 4> kPbcKeys{"Vector1", "Vector2", "Vector3", "Offset"};

bool announcesPbcBox(std::string_view comment) {
    return comment.find(kPbcMarker) != std::string_view::npos;
}

bool isPbcKey(std::string_view word) {
    return std::find(kPbcKeys.begin(), kPbcKeys.end(), word) != kPbcKeys.end();
}

// For index(): moves past the blank and box lines after a %PBC frame's rows, so that they
// belong to the frame (parse() checks them); stops before anything else.
void skipPbcBox(TextFrameScanner& scanner) {
    std::uint64_t offset = scanner.offset(), lineNumber = scanner.lineNumber();
    std::string_view line;
    while (scanner.nextLine(line)) {
        std::string_view rest = line;
        const std::string_view key = nextToken(rest);
        if (key.empty())
            continue;
        if (!isPbcKey(key))
            break;
        offset = scanner.offset();
        lineNumber = scanner.lineNumber();
    }
    scanner.seek(offset, lineNumber);
}

// The box of the lines after a %PBC frame's rows: all four, in order, blank lines between.
Box pbcBoxOf(LineReader& lines) {
    std::array<glm::dvec3, 4> vectors{};
    for (std::size_t k = 0; k < kPbcKeys.size(); ++k) {
        const std::string key(kPbcKeys[k]);
        const std::string what = "the '" + key + " x y z' line that %PBC in the comment announces";
        std::string_view line;
        do
            line = lines.require(what);
        while (trimmed(line).empty());
        std::string_view rest = line;
        if (nextToken(rest) != key)
            throw Error("is not " + what, lines.here(key, std::string(trimmed(line))));
        for (int axis = 0; axis < 3; ++axis)
            vectors[k][axis] = requireFinite(nextToken(rest), lines.here(key));
        if (!nextToken(rest).empty())
            throw Error("has more than three numbers", lines.here(key, std::string(line)));
    }
    const Box box(vectors[3], glm::dmat3(vectors[0], vectors[1], vectors[2]), {true, true, true});
    if (box.isEmpty())
        throw Error("the cell vectors span no volume, so the box cannot be periodic",
                    lines.here("Vector3"));
    return box;
}

// What a field of an atom row is for.
enum class Target { TypeName, Position, Velocity, Id, Real, Integer, Logical, Skip };
struct Field {
    Target target;
    int component = 0;      // 0..2 for positions and velocities
    std::size_t column = 0; // into ParticleFrame::columns
    std::string label;      // for messages
};

// How to read a row: one entry per whitespace-separated field, and which per-particle
// quantities the rows provide.
struct RowPlan {
    std::vector<Field> fields;
    bool types = false;
    bool velocities = false;
    bool ids = false;
};

// The fields of a row as Properties= declares them; adds the float columns to `frame`.
RowPlan planFromProperties(const KeyValue& properties, ParticleFrame& frame,
                           const ErrorContext& where) {
    ErrorContext context = where;
    context.field = "Properties";
    context.value = properties.value;
    if (properties.unterminated)
        throw Error("has an opening quote without a closing one", context);
    std::vector<std::string_view> parts;
    std::string_view rest = properties.value;
    while (true) {
        const std::size_t colon = rest.find(':');
        parts.push_back(rest.substr(0, colon));
        if (colon == std::string_view::npos)
            break;
        rest.remove_prefix(colon + 1);
    }
    if (parts.size() % 3 != 0)
        throw Error("must be name:type:count triples", context);

    RowPlan plan;
    std::vector<Field>& fields = plan.fields;
    bool havePositions = false;
    for (std::size_t p = 0; p < parts.size(); p += 3) {
        const std::string name(parts[p]);
        const std::string_view type = parts[p + 1];
        std::int64_t count = 0;
        if (name.empty() || type.size() != 1 ||
            std::string_view("SRIL").find(type[0]) == std::string_view::npos ||
            !parseNumber(parts[p + 2], count) || count < 1 || count > 1000)
            throw Error("has a malformed entry '" + name + ":" + std::string(type) + ":" +
                            std::string(parts[p + 2]) +
                            "' (name:type:count with type S, R, I or L)",
                        context);
        const auto require = [&](bool ok, const char* what) {
            if (!ok)
                throw Error("column '" + name + "' must be " + what, context);
        };
        const bool isVelocity = name == "vel" || name == "velo" || name == "velocities";
        if ((name == "species" || name == "type_name") && !plan.types) {
            require(count == 1, "a single column");
            fields.push_back({Target::TypeName, 0, 0, name});
            plan.types = true;
        } else if (name == "pos" && !havePositions) {
            require(type == "R" && count == 3, "R:3");
            for (int c = 0; c < 3; ++c)
                fields.push_back({Target::Position, c, 0, std::string(1, char('x' + c))});
            havePositions = true;
        } else if (isVelocity && !plan.velocities) {
            require(type == "R" && count == 3, "R:3");
            for (int c = 0; c < 3; ++c)
                fields.push_back({Target::Velocity, c, 0, "v" + std::string(1, char('x' + c))});
            plan.velocities = true;
        } else if (name == "id" && !plan.ids) {
            require(type == "I" && count == 1, "I:1");
            fields.push_back({Target::Id, 0, 0, name});
            plan.ids = true;
        } else if (type == "S") {
            for (std::int64_t c = 0; c < count; ++c)
                fields.push_back({Target::Skip, 0, 0, name});
        } else {
            const Target target = type == "R"   ? Target::Real
                                  : type == "I" ? Target::Integer
                                                : Target::Logical;
            for (std::int64_t c = 0; c < count; ++c) {
                const std::string columnName = count == 1 ? name : name + "." + std::to_string(c);
                fields.push_back({target, 0, frame.columns.size(), columnName});
                frame.columns.push_back({columnName, {}});
            }
        }
    }
    if (!havePositions)
        throw Error("has no pos:R:3 column", context);
    return plan;
}

// The fields of a plain XYZ row, `species x y z [more]`, decided on its first row.
RowPlan plainPlan(std::string_view firstRow, ParticleFrame& frame) {
    RowPlan plan;
    plan.types = true;
    std::vector<Field>& fields = plan.fields;
    fields = {{Target::TypeName, 0, 0, "species"},
              {Target::Position, 0, 0, "x"},
              {Target::Position, 1, 0, "y"},
              {Target::Position, 2, 0, "z"}};
    std::string_view rest = firstRow;
    for (int skipped = 0; skipped < 4; ++skipped)
        nextToken(rest);
    for (std::string_view token = nextToken(rest); !token.empty(); token = nextToken(rest)) {
        const std::string name = "column" + std::to_string(fields.size() + 1);
        double value = 0.0;
        if (parseNumber(token, value)) {
            fields.push_back({Target::Real, 0, frame.columns.size(), name});
            frame.columns.push_back({name, {}});
        } else {
            fields.push_back({Target::Skip, 0, 0, name});
        }
    }
    return plan;
}

std::size_t countTokens(std::string_view line) {
    std::size_t count = 0;
    while (!nextToken(line).empty())
        ++count;
    return count;
}

void parseRow(std::string_view line, const RowPlan& plan, ParticleFrame& frame,
              TypeNameTable& types, const LineReader& lines) {
    const std::vector<Field>& fields = plan.fields;
    std::string_view rest = line;
    glm::dvec3 position(0.0), velocity(0.0);
    for (const Field& field : fields) {
        const std::string_view token = nextToken(rest);
        if (token.empty())
            throw Error("the row has " + std::to_string(countTokens(line)) + " fields but " +
                            std::to_string(fields.size()) +
                            " are expected (does the atom count disagree with the rows?)",
                        lines.here(field.label, std::string(line)));
        switch (field.target) {
        case Target::TypeName: {
            double number = 0.0;
            std::int64_t type = 0;
            if (parseNumber(token, number) && !(parseNumber(token, type) && type >= 1))
                throw Error("a numeric particle type must be a positive integer (a LAMMPS type "
                            "or an atomic number)",
                            lines.here(field.label, std::string(token)));
            frame.typeIndices.push_back(types.indexOf(token));
            break;
        }
        case Target::Position:
            position[field.component] = requireFinite(token, lines.here(field.label));
            break;
        case Target::Velocity:
            velocity[field.component] = requireFinite(token, lines.here(field.label));
            break;
        case Target::Id:
            frame.ids.push_back(
                requireNumber<std::int64_t>(token, lines.here(field.label), "an integer"));
            break;
        case Target::Real:
            frame.columns[field.column].values.push_back(static_cast<float>(
                requireNumber<double>(token, lines.here(field.label), "a number")));
            break;
        case Target::Integer:
            frame.columns[field.column].values.push_back(static_cast<float>(
                requireNumber<std::int64_t>(token, lines.here(field.label), "an integer")));
            break;
        case Target::Logical: {
            bool value = false;
            if (!parseLogical(token, value))
                throw Error("is not a logical value (T or F)",
                            lines.here(field.label, std::string(token)));
            frame.columns[field.column].values.push_back(value ? 1.0f : 0.0f);
            break;
        }
        case Target::Skip:
            break;
        }
    }
    if (!nextToken(rest).empty())
        throw Error("the row has " + std::to_string(countTokens(line)) + " fields but " +
                        std::to_string(fields.size()) + " are expected",
                    lines.here("", std::string(line)));
    frame.positions.push_back(position);
    if (plan.velocities)
        frame.velocities.push_back(velocity);
}

// Duplicate IDs would make selections ambiguous.
void requireUniqueIds(const ParticleFrame& frame, std::uint64_t firstRowLine,
                      const std::string& file) {
    std::vector<std::pair<std::int64_t, std::size_t>> sorted(frame.ids.size());
    for (std::size_t i = 0; i < frame.ids.size(); ++i)
        sorted[i] = {frame.ids[i], i};
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 1; i < sorted.size(); ++i)
        if (sorted[i].first == sorted[i - 1].first)
            throw Error("this ID was already used at line " +
                            std::to_string(firstRowLine + sorted[i - 1].second),
                        ErrorContext::atLine(
                            file, static_cast<std::int64_t>(firstRowLine + sorted[i].second), "id",
                            std::to_string(sorted[i].first)));
}

// An atom count line holds exactly one non-negative integer.
bool parseCountLine(std::string_view line, std::uint64_t& count) {
    return parseNumber(trimmed(line), count);
}

} // namespace

bool ExtendedXyzFormat::recognises(std::string_view fileName, std::string_view head) const {
    if (hasExtension(fileName, "xyz") || hasExtension(fileName, "extxyz"))
        return true;
    // Content: a count line, a comment line, then a row `name x y z ...`.
    std::string_view rest = head;
    const auto line = [&rest]() {
        const std::size_t end = rest.find('\n');
        const std::string_view out = rest.substr(0, end);
        rest.remove_prefix(end == std::string_view::npos ? rest.size() : end + 1);
        return out;
    };
    std::uint64_t count = 0;
    if (!parseCountLine(line(), count) || rest.empty())
        return false;
    line();
    std::string_view row = line();
    nextToken(row);
    double value = 0.0;
    for (int axis = 0; axis < 3; ++axis)
        if (!parseNumber(nextToken(row), value))
            return false;
    return true;
}

void ExtendedXyzFormat::index(const RandomAccessFile& file, const std::string& displayName,
                              FrameIndex& index, ProgressToken& progress) const {
    const std::uint64_t fileSize = file.size();
    progress.setTotal(fileSize);
    if (fileSize == 0)
        throw Error("is empty", ErrorContext::atByte(displayName, 0));
    TextFrameScanner scanner(file, index.indexedBytes, index.indexedLines + 1, progress);
    index.trailingProblem.reset();
    const auto stop = [&](const std::string& problem, std::uint64_t line) {
        stopIndexing(index, displayName, problem, line);
    };

    std::string_view line;
    while (true) {
        std::uint64_t start = scanner.offset(), firstLine = scanner.lineNumber();
        bool found = false;
        while ((found = scanner.nextLine(line)) && trimmed(line).empty()) {
            start = scanner.offset();
            firstLine = scanner.lineNumber();
        }
        if (!found)
            break;
        std::uint64_t count = 0;
        if (!parseCountLine(line, count)) {
            stop("expected the atom count that starts a frame, found '" +
                     std::string(trimmed(line).substr(0, 40)) + "'" +
                     (index.frames.empty()
                          ? std::string()
                          : " (does the previous frame's atom count disagree with its rows?)"),
                 firstLine);
            break;
        }
        if (!scanner.nextLine(line)) {
            stop("the file ends after the atom count, before the comment line (truncated "
                 "frame left out)",
                 firstLine);
            break;
        }
        const std::optional<std::int64_t> timestep = timestepOf(parseKeyValues(line));
        const bool pbcBox = announcesPbcBox(line);
        const std::uint64_t rows = scanner.skipLines(count);
        if (rows < count) {
            stop(truncatedRowsProblem(count, rows), firstLine);
            break;
        }
        if (pbcBox)
            skipPbcBox(scanner);
        appendFrame(index, scanner, start, firstLine, timestep, count);
    }
    finishIndexing(index, displayName, progress, fileSize);
}

ParticleFrame ExtendedXyzFormat::parse(std::string_view bytes, const FrameIndexEntry& entry,
                                       const std::string& displayName) const {
    LineReader lines(bytes, entry.firstLine, displayName);
    std::uint64_t count = 0;
    const std::string_view countLine = lines.require("the atom count");
    if (!parseCountLine(countLine, count))
        throw Error("is not an atom count", lines.here("atom count", std::string(countLine)));
    const std::uint64_t countLineNumber = lines.lineNumber();
    // Every row takes at least two bytes: a larger count cannot be right, and must not
    // reserve memory.
    if (count > bytes.size() / 2)
        throw Error("is more atoms than the frame has rows",
                    lines.here("atom count", std::to_string(count)));
    const std::string_view comment = lines.require("the comment line");
    const std::vector<KeyValue> pairs = parseKeyValues(comment);
    const ErrorContext commentLine = lines.here();
    const bool pbcBox = announcesPbcBox(comment);

    ParticleFrame frame;
    frame.timestep = timestepOf(pairs).value_or(entry.timestep);
    if (!pbcBox)
        frame.box = boxOf(pairs, commentLine);
    frame.ids.reserve(count);
    frame.positions.reserve(count);
    frame.typeIndices.reserve(count);
    const KeyValue* properties = find(pairs, "Properties");
    RowPlan plan;
    if (properties) {
        plan = planFromProperties(*properties, frame, commentLine);
        for (FloatColumn& column : frame.columns)
            column.values.reserve(count);
        if (plan.velocities)
            frame.velocities.reserve(count);
    }

    TypeNameTable types(frame.typeNames);
    const std::uint64_t firstRowLine = lines.lineNumber() + 1;
    for (std::uint64_t row = 0; row < count; ++row) {
        const std::string_view line =
            lines.require("row " + std::to_string(row + 1) + " of the " + std::to_string(count) +
                          " atoms announced at line " + std::to_string(countLineNumber));
        if (plan.fields.empty()) {
            plan = plainPlan(line, frame);
            for (FloatColumn& column : frame.columns)
                column.values.reserve(count);
        }
        parseRow(line, plan, frame, types, lines);
        if (!plan.ids)
            frame.ids.push_back(static_cast<std::int64_t>(row) + 1);
        if (!plan.types)
            frame.typeIndices.push_back(types.indexOf("1"));
    }
    if (pbcBox)
        frame.box = pbcBoxOf(lines);
    std::string_view extra;
    while (lines.next(extra))
        if (!trimmed(extra).empty())
            throw Error("the frame has more rows than the " + std::to_string(count) +
                            " atoms announced at line " + std::to_string(countLineNumber),
                        lines.here("", std::string(extra)));
    if (plan.ids)
        requireUniqueIds(frame, firstRowLine, displayName);
    ParticleShapes(frame).requireDrawable(displayName, firstRowLine);
    return frame;
}

const TrajectoryFormat& extendedXyzFormat() {
    static const ExtendedXyzFormat format;
    return format;
}

} // namespace coalesce::model::io
