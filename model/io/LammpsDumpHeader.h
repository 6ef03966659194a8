#pragma once
// Internal to LammpsDumpFormat.cpp: the ITEM blocks of a frame header and the column layout of
// ITEM: ATOMS, shared by index() and parse() so both accept exactly the same headers.

#include "model/data/Box.h"
#include "model/data/Error.h"
#include "model/io/TextParsing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

namespace coalesce::model::io::lammps {

constexpr std::string_view kItem = "ITEM:";

inline bool isBlankLine(std::string_view line) {
    return trimmed(line).empty();
}

// True when `line` may be the start of an item line cut off by the end of the file.
inline bool couldStartItem(std::string_view line) {
    return line.starts_with(kItem) || kItem.starts_with(line);
}

inline std::string lineRef(const std::string& file, std::uint64_t line) {
    return file + ":" + std::to_string(line);
}

// ---------------------------------------------------------------------------------------------
// Frame header: the ITEM blocks before ITEM: ATOMS. Shared by index() and parse(), so both
// accept and refuse exactly the same headers.

struct FrameHeader {
    std::int64_t timestep = 0;
    std::uint64_t atomCount = 0;
    std::uint64_t atomCountLine = 0;
    Box box;
    std::string columns; // the text after "ITEM: ATOMS"
    std::uint64_t columnsLine = 0;
};

class HeaderReader {
public:
    // `startOfFile`: the first line read is the file's first line, where a line that is not an
    // item means the file is not a LAMMPS dump at all.
    HeaderReader(const std::string& file, bool startOfFile)
        : file_(file), startOfFile_(startOfFile) {}

    // Consumes one line (without its line end); true once the ITEM: ATOMS line was read.
    bool feed(std::string_view line, std::uint64_t lineNumber) {
        const bool first = startOfFile_;
        startOfFile_ = false;
        switch (expect_) {
        case Expect::Item:
            return item(line, lineNumber, first);
        case Expect::Timestep:
            header_.timestep = requireNumber<std::int64_t>(
                trimmed(line), ErrorContext::atLine(file_, lineNumber, "TIMESTEP"), "an integer");
            break;
        case Expect::AtomCount:
            header_.atomCount = requireNumber<std::uint64_t>(
                trimmed(line), ErrorContext::atLine(file_, lineNumber, "NUMBER OF ATOMS"),
                "a non-negative integer");
            header_.atomCountLine = lineNumber;
            break;
        case Expect::Ignored:
            break;
        case Expect::BoxLine:
            boxLine(line, lineNumber);
            if (++boxLines_ < 3)
                return false;
            makeBox(lineNumber);
            break;
        }
        expect_ = Expect::Item;
        return false;
    }

    const FrameHeader& header() const { return header_; }

    // What the next line must hold, for "ends where ... was expected".
    std::string expecting() const {
        switch (expect_) {
        case Expect::Item:
            return "a header item ('ITEM: ...')";
        case Expect::Timestep:
            return "the TIMESTEP value";
        case Expect::AtomCount:
            return "the NUMBER OF ATOMS value";
        case Expect::Ignored:
            return "the value of an ITEM: TIME or ITEM: UNITS line";
        case Expect::BoxLine:
            return "BOX BOUNDS line " + std::to_string(boxLines_ + 1) + " of 3";
        }
        return {};
    }

private:
    enum class Expect { Item, Timestep, AtomCount, Ignored, BoxLine };
    enum Seen { kTimestep = 1, kAtomCount = 2, kBox = 4 };

    bool item(std::string_view line, std::uint64_t lineNumber, bool firstLineOfFile) {
        if (!line.starts_with(kItem)) {
            if (firstLineOfFile)
                throw Error("is not a LAMMPS text dump: its first line should be 'ITEM: TIMESTEP'",
                            ErrorContext::atLine(file_, lineNumber, "", std::string(line)));
            throw Error("is not a header item ('ITEM: ...') of a LAMMPS dump frame",
                        ErrorContext::atLine(file_, lineNumber, "", std::string(line)));
        }
        const std::string_view name = trimmed(line.substr(kItem.size()));
        if (name == "TIMESTEP") {
            see(kTimestep, name, lineNumber);
            expect_ = Expect::Timestep;
        } else if (name == "NUMBER OF ATOMS") {
            see(kAtomCount, name, lineNumber);
            expect_ = Expect::AtomCount;
        } else if (name == "TIME" || name == "UNITS") {
            expect_ = Expect::Ignored; // written by dump_modify time / units: not needed here
        } else if (name.starts_with("BOX BOUNDS")) {
            see(kBox, "BOX BOUNDS", lineNumber);
            boxKeywords(name.substr(10), lineNumber);
            expect_ = Expect::BoxLine;
        } else if (name.starts_with("ATOMS") && (name.size() == 5 || isBlank(name[5]))) {
            for (const auto& [bit, what] : {std::pair{kTimestep, "ITEM: TIMESTEP"},
                                            std::pair{kAtomCount, "ITEM: NUMBER OF ATOMS"},
                                            std::pair{kBox, "ITEM: BOX BOUNDS"}})
                if (!(seen_ & bit))
                    throw Error(std::string("frame header has no ") + what,
                                ErrorContext::atLine(file_, lineNumber, "ITEM: ATOMS"));
            header_.columns = std::string(name.substr(5));
            header_.columnsLine = lineNumber;
            return true;
        } else {
            throw Error("is not an item of a LAMMPS particle dump (dump atom or custom)",
                        ErrorContext::atLine(file_, lineNumber, "ITEM", std::string(name)));
        }
        return false;
    }

    void see(Seen bit, std::string_view name, std::uint64_t lineNumber) {
        if (seen_ & bit)
            throw Error("appears twice in one frame header",
                        ErrorContext::atLine(file_, lineNumber, std::string(name)));
        seen_ |= bit;
    }

    // "xy xz yz" for a triclinic box, then one boundary flag pair per axis (pp, ff, ss, mm,
    // mixed like fs): only pp is periodic.
    void boxKeywords(std::string_view rest, std::uint64_t lineNumber) {
        std::vector<std::string_view> words;
        for (std::string_view w = nextToken(rest); !w.empty(); w = nextToken(rest))
            words.push_back(w);
        std::size_t next = 0;
        if (words.size() >= 3 && words[0] == "xy" && words[1] == "xz" && words[2] == "yz") {
            triclinic_ = true;
            next = 3;
        }
        if (words.size() == next) {
            // LAMMPS versions before 2010 wrote no flags. Their boxes were almost always
            // periodic, and minimum-image distances stay right for them when we assume so.
            periodic_ = {true, true, true};
            return;
        }
        if (words.size() != next + 3)
            throw Error("should be 'BOX BOUNDS [xy xz yz] xx yy zz' with one boundary flag pair "
                        "per axis (general triclinic 'abc origin' boxes are not supported)",
                        ErrorContext::atLine(file_, lineNumber, "BOX BOUNDS", std::string(rest)));
        for (int axis = 0; axis < 3; ++axis) {
            const std::string_view flag = words[next + axis];
            const auto valid = [](char c) { return c == 'p' || c == 'f' || c == 's' || c == 'm'; };
            if (flag.size() != 2 || !valid(flag[0]) || !valid(flag[1]))
                throw Error(
                    "is not a boundary flag pair (two of p, f, s, m)",
                    ErrorContext::atLine(file_, lineNumber, "BOX BOUNDS", std::string(flag)));
            periodic_[axis] = flag == "pp";
        }
    }

    void boxLine(std::string_view line, std::uint64_t lineNumber) {
        const ErrorContext where = ErrorContext::atLine(file_, lineNumber, "BOX BOUNDS");
        std::string_view rest = line;
        auto& bounds = bounds_[boxLines_];
        const std::size_t values = triclinic_ ? 3 : 2;
        for (std::size_t i = 0; i < values; ++i)
            bounds[i] = requireFinite(nextToken(rest), where);
        if (!trimmed(rest).empty())
            throw Error(triclinic_ ? "has more than 'low high tilt'"
                                   : "has more than 'low high' (a tilt factor needs 'BOX BOUNDS "
                                     "xy xz yz')",
                        ErrorContext::atLine(file_, lineNumber, "BOX BOUNDS", std::string(line)));
    }

    // For a triclinic box LAMMPS writes the bounding box of the tilted cell and the tilt factors
    // (Howto triclinic: xlo_bound = xlo + min(0, xy, xz, xy + xz), xhi_bound = xhi + max(0, xy,
    // xz, xy + xz), ylo_bound = ylo + min(0, yz), yhi_bound = yhi + max(0, yz)); undo that to get
    // the origin and the cell vectors a = (lx, 0, 0), b = (xy, ly, 0), c = (xz, yz, lz).
    void makeBox(std::uint64_t lineNumber) {
        double xlo = bounds_[0][0], xhi = bounds_[0][1];
        double ylo = bounds_[1][0], yhi = bounds_[1][1];
        const double zlo = bounds_[2][0], zhi = bounds_[2][1];
        const double xy = bounds_[0][2], xz = bounds_[1][2], yz = bounds_[2][2];
        if (triclinic_) {
            xlo -= std::min({0.0, xy, xz, xy + xz});
            xhi -= std::max({0.0, xy, xz, xy + xz});
            ylo -= std::min(0.0, yz);
            yhi -= std::max(0.0, yz);
        }
        const std::array<double, 3> lengths{xhi - xlo, yhi - ylo, zhi - zlo};
        for (int axis = 0; axis < 3; ++axis)
            if (!(lengths[axis] >= 0.0))
                throw Error(triclinic_ ? "gives a negative cell length once the tilt is removed"
                                       : "has its upper bound below its lower bound",
                            ErrorContext::atLine(file_, lineNumber - 2 + axis, "BOX BOUNDS"));
        const glm::dmat3 cell(glm::dvec3(lengths[0], 0.0, 0.0), glm::dvec3(xy, lengths[1], 0.0),
                              glm::dvec3(xz, yz, lengths[2]));
        header_.box = Box(glm::dvec3(xlo, ylo, zlo), cell, periodic_);
    }

    const std::string& file_;
    bool startOfFile_;
    Expect expect_ = Expect::Item;
    int seen_ = 0;
    bool triclinic_ = false;
    std::array<bool, 3> periodic_{true, true, true};
    std::array<std::array<double, 3>, 3> bounds_{};
    int boxLines_ = 0;
    FrameHeader header_;
};

// ---------------------------------------------------------------------------------------------
// Column layout of ITEM: ATOMS.

enum class Role : std::uint8_t {
    Id,
    Type,
    Element,
    Skip,
    Molecule,
    Position,
    Velocity,
    Image,
    Float
};
enum class Coordinates { Wrapped, Scaled, Unwrapped, ScaledUnwrapped };

struct Column {
    Role role = Role::Float;
    std::uint8_t axis = 0;
    std::uint32_t floatIndex = 0;
    std::string name;
};

struct Layout {
    std::vector<Column> columns;
    Coordinates coordinates = Coordinates::Wrapped;
    bool velocities = false;
    bool images = false;
    bool molecules = false;
    // Without an id column particles are numbered by row (1..N); without type or element
    // they all get type "1". Both are what OVITO does with such files.
    bool rowIds = false;
    bool singleType = false;
    std::vector<std::string> floatNames;
};

// True when the text after "ITEM: ATOMS" names an id column: index() needs this before any
// atom line is read, to refuse a changing atom count that row numbering cannot follow.
inline bool namesIdColumn(std::string_view columns) {
    for (std::string_view w = nextToken(columns); !w.empty(); w = nextToken(columns))
        if (w == "id")
            return true;
    return false;
}

// The notices of a layout that numbers rows or gives one type: assumptions a user should know.
inline std::vector<std::string> noticesOf(const Layout& layout, const FrameHeader& header,
                                          const std::string& file) {
    const ErrorContext where = ErrorContext::atLine(file, header.columnsLine, "ITEM: ATOMS",
                                                    std::string(trimmed(header.columns)));
    std::vector<std::string> notices;
    if (layout.rowIds)
        notices.push_back(
            Error("has no 'id' column: particles are numbered 1..N in row order, so following "
                  "them across frames assumes the file keeps the atoms in the same order",
                  where)
                .what());
    if (layout.singleType)
        notices.push_back(
            Error("has no 'type' or 'element' column: every particle gets type 1", where).what());
    return notices;
}

inline Layout layoutOf(const FrameHeader& header, const std::string& file) {
    std::vector<std::string_view> names;
    std::string_view rest = header.columns;
    for (std::string_view w = nextToken(rest); !w.empty(); w = nextToken(rest))
        names.push_back(w);
    const auto headerError = [&](const std::string& message) {
        return Error(message, ErrorContext::atLine(file, header.columnsLine, "ITEM: ATOMS",
                                                   std::string(trimmed(header.columns))));
    };
    std::unordered_set<std::string_view> unique;
    for (std::string_view name : names)
        if (!unique.insert(name).second)
            throw headerError("names column '" + std::string(name) + "' twice");
    const auto find = [&](std::string_view name) -> std::ptrdiff_t {
        const auto it = std::find(names.begin(), names.end(), name);
        return it == names.end() ? -1 : it - names.begin();
    };
    const auto triple = [&](std::string_view a, std::string_view b, std::string_view c) {
        std::array<std::ptrdiff_t, 3> at{find(a), find(b), find(c)};
        const bool complete = at[0] >= 0 && at[1] >= 0 && at[2] >= 0;
        return complete ? at : std::array<std::ptrdiff_t, 3>{-1, -1, -1};
    };

    Layout layout;
    layout.columns.resize(names.size());
    for (std::size_t i = 0; i < names.size(); ++i)
        layout.columns[i].name = std::string(names[i]);
    const auto assign = [&](std::ptrdiff_t at, Role role, std::uint8_t axis = 0) {
        layout.columns[at].role = role;
        layout.columns[at].axis = axis;
    };

    if (const std::ptrdiff_t id = find("id"); id >= 0)
        assign(id, Role::Id);
    else
        layout.rowIds = true;
    const std::ptrdiff_t type = find("type"), element = find("element");
    // Element names carry the types when both are written; the numbers add nothing then.
    if (element >= 0) {
        assign(element, Role::Element);
        if (type >= 0)
            assign(type, Role::Skip);
    } else if (type >= 0) {
        assign(type, Role::Type);
    } else {
        layout.singleType = true;
    }

    // Wrapped first (what analysis wants), then scaled, then unwrapped; the others stay
    // float columns.
    constexpr std::array<std::array<std::string_view, 3>, 4> kCoordinates{
        {{"x", "y", "z"}, {"xs", "ys", "zs"}, {"xu", "yu", "zu"}, {"xsu", "ysu", "zsu"}}};
    bool positioned = false;
    for (std::size_t kind = 0; kind < kCoordinates.size() && !positioned; ++kind) {
        const auto at = triple(kCoordinates[kind][0], kCoordinates[kind][1], kCoordinates[kind][2]);
        if (at[0] < 0)
            continue;
        for (std::uint8_t axis = 0; axis < 3; ++axis)
            assign(at[axis], Role::Position, axis);
        layout.coordinates = static_cast<Coordinates>(kind);
        positioned = true;
    }
    if (!positioned)
        throw headerError("has no complete coordinate triple (x y z, xs ys zs, xu yu zu or "
                          "xsu ysu zsu)");
    if (const auto at = triple("vx", "vy", "vz"); at[0] >= 0) {
        for (std::uint8_t axis = 0; axis < 3; ++axis)
            assign(at[axis], Role::Velocity, axis);
        layout.velocities = true;
    }
    if (const auto at = triple("ix", "iy", "iz"); at[0] >= 0) {
        for (std::uint8_t axis = 0; axis < 3; ++axis)
            assign(at[axis], Role::Image, axis);
        layout.images = true;
    }
    if (const std::ptrdiff_t mol = find("mol"); mol >= 0) {
        assign(mol, Role::Molecule);
        layout.molecules = true;
    }
    for (Column& column : layout.columns)
        if (column.role == Role::Float) {
            column.floatIndex = static_cast<std::uint32_t>(layout.floatNames.size());
            layout.floatNames.push_back(column.name);
        }
    return layout;
}

} // namespace coalesce::model::io::lammps
