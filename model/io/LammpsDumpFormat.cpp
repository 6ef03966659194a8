#include "model/io/LammpsDumpFormat.h"

#include "model/data/Elements.h"
#include "model/data/HugePages.h"
#include "model/data/ParticleShapes.h"
#include "model/io/LammpsAtomParser.h"
#include "model/io/LammpsDumpHeader.h"
#include "model/io/LammpsDumpScanner.h"
#include "model/io/TextParsing.h"

#include <algorithm>
#include <thread>

namespace coalesce::model::io {
using namespace lammps;

LammpsDumpFormat::LammpsDumpFormat() = default;

LammpsDumpFormat::LammpsDumpFormat(Options options) : options_(options) {}

bool LammpsDumpFormat::recognises(std::string_view fileName, std::string_view head) const {
    const std::string_view start = trimmed(head);
    for (std::string_view first : {"ITEM: TIMESTEP", "ITEM: UNITS", "ITEM: TIME"})
        if (start.starts_with(first))
            return true;
    // By name too, so that a damaged or empty dump gets this reader's precise message rather
    // than "unknown format".
    const std::string_view base = fileName.substr(fileName.find_last_of('/') + 1);
    return base.ends_with(".lammpstrj") || base.ends_with(".dump") || base.starts_with("dump.");
}

void LammpsDumpFormat::index(const RandomAccessFile& file, const std::string& displayName,
                             FrameIndex& index, ProgressToken& progress) const {
    const std::uint64_t size = file.size();
    if (size == 0)
        throw Error("is empty", ErrorContext::atByte(displayName, 0));
    if (index.indexedBytes > size)
        throw Error("has " + std::to_string(size) + " bytes, fewer than the " +
                        std::to_string(index.indexedBytes) +
                        " already indexed: was it replaced while open?",
                    ErrorContext::inFile(displayName));
    if (!index.frames.empty() && index.indexedBytes > 0) {
        // A scan that ended in a line without line end kept its last frame although a writer
        // may have been cut off in that line: read that frame again, now that more may be there.
        std::string last;
        file.read(index.indexedBytes - 1, 1, last);
        const FrameIndexEntry& back = index.frames.back();
        if (last[0] != '\n' && back.offset + back.length == index.indexedBytes) {
            index.indexedBytes = back.offset;
            index.indexedLines = back.firstLine - 1;
            index.frames.pop_back();
        }
    }
    progress.setTotal(size);
    index.trailingProblem.reset();
    Scanner in(file, displayName, size, index.indexedBytes, index.indexedLines + 1, progress);

    const auto leaveOut = [&](const std::string& what, std::uint64_t line) {
        index.trailingProblem =
            Error(what + ": the incomplete frame is left out (is the file still being written?)",
                  ErrorContext::atLine(displayName, static_cast<std::int64_t>(line)))
                .what();
    };
    const auto endsMidLine = [&](std::uint64_t line) {
        leaveOut("the file ends in the middle of this line (no line end)", line);
    };
    // The last frame has fewer atom lines than announced: name how many it has.
    const auto leaveOutCutFrame = [&](std::uint64_t atomsOffset, std::uint64_t atomsLine,
                                      std::uint64_t frameLine, std::uint64_t atoms) {
        in.seek(atomsOffset, atomsLine);
        std::uint64_t rows = 0;
        std::uint64_t lastRowLine = atomsLine - 1;
        bool cut = false;
        std::string_view row;
        bool rowTerminated = true;
        while (!cut && in.nextLine(row, rowTerminated)) {
            if (isBlankLine(row))
                continue;
            cut = !rowTerminated;
            if (!cut) {
                ++rows;
                lastRowLine = in.lineNumber();
            }
        }
        const std::string frame = " of the " + std::to_string(atoms) +
                                  " atom lines of the frame from " +
                                  lineRef(displayName, frameLine);
        if (cut)
            leaveOut("the file ends in the middle of atom line " + std::to_string(rows + 1) + frame,
                     in.lineNumber());
        else
            leaveOut("the file ends after " + std::to_string(rows) + frame, lastRowLine);
    };

    std::string_view line;
    bool terminated = true;
    bool haveLine = false; // `line` is the first line of the next frame, already read
    for (;;) {
        progress.setDone(in.offset());
        progress.throwIfCancelled();
        if (!haveLine) {
            do {
                if (!in.nextLine(line, terminated)) {
                    progress.setDone(size);
                    return;
                }
            } while (terminated && isBlankLine(line));
        }
        haveLine = false;
        const std::uint64_t frameOffset = in.lineOffset();
        const std::uint64_t frameLine = in.lineNumber();
        const bool startOfFile = index.frames.empty() && index.indexedBytes == 0;
        if (!terminated) {
            if (isBlankLine(line)) {
                progress.setDone(size);
                return;
            }
            if (!(startOfFile && !couldStartItem(line)))
                return endsMidLine(frameLine);
        }

        HeaderReader header(displayName, startOfFile);
        bool complete = header.feed(line, frameLine);
        while (!complete) {
            if (!in.nextLine(line, terminated))
                return leaveOut("the file ends in a frame header, where " + header.expecting() +
                                    " was expected",
                                in.line());
            if (!terminated)
                return endsMidLine(in.lineNumber());
            complete = header.feed(line, in.lineNumber());
        }

        const std::uint64_t atoms = header.header().atomCount;
        // Row numbers stand for IDs only while every frame has the same rows.
        if (!index.frames.empty() && atoms != index.frames.back().particleCount &&
            !namesIdColumn(header.header().columns))
            throw Error("changes from " + std::to_string(index.frames.back().particleCount) +
                            " atoms (frame from " +
                            lineRef(displayName, index.frames.back().firstLine) + ") to " +
                            std::to_string(atoms) +
                            " in a file without an 'id' column: particles numbered by row "
                            "cannot be followed across frames",
                        ErrorContext::atLine(displayName, header.header().atomCountLine,
                                             "NUMBER OF ATOMS", std::to_string(atoms)));
        const std::uint64_t atomsOffset = in.offset();
        const std::uint64_t atomsLine = in.line();
        const std::uint64_t skipped = in.skipAtomLines(atoms);
        const auto record = [&](std::uint64_t end, std::uint64_t linesBefore) {
            index.frames.push_back(
                {frameOffset, end - frameOffset, frameLine, header.header().timestep, atoms});
            index.indexedBytes = end;
            index.indexedLines = linesBefore;
        };
        // What follows the atom lines: the next frame's first item, blank lines (part of this
        // frame), more lines than NUMBER OF ATOMS says, or the end of the file. A frame whose
        // count does not match its lines is still a frame: parse() reports it, for that frame
        // alone, while the others stay readable.
        std::uint64_t frameEnd = size;
        bool extraRows = false;
        bool lastLineOpen = false; // the frame's last atom line has no line end
        while (in.nextLine(line, terminated)) {
            if (!terminated) {
                const bool blank = isBlankLine(line);
                const bool item = line.starts_with(kItem) ||
                                  (skipped == atoms && !extraRows && couldStartItem(line));
                if (!blank && item) {
                    // The next frame's first line, cut off: this frame ends before it.
                    record(in.lineOffset(), in.lineNumber() - 1);
                    return endsMidLine(in.lineNumber());
                }
                lastLineOpen = skipped + 1 == atoms && !blank;
                if (skipped < atoms && !blank && !lastLineOpen)
                    return leaveOutCutFrame(atomsOffset, atomsLine, frameLine, atoms);
                break;
            }
            if (line.starts_with(kItem)) {
                frameEnd = in.lineOffset();
                haveLine = true;
                break;
            }
            extraRows = extraRows || !isBlankLine(line);
        }
        if (skipped < atoms && !haveLine && !lastLineOpen)
            return leaveOutCutFrame(atomsOffset, atomsLine, frameLine, atoms);
        record(frameEnd, (haveLine ? in.lineNumber() : in.line()) - 1);
        if (lastLineOpen)
            index.trailingProblem =
                Error("the file's last line has no line end. Files written by other tools may "
                      "end so; a file still being written may have its last value cut off. The "
                      "frame is kept, and read again when the file is indexed again",
                      ErrorContext::atLine(displayName, static_cast<std::int64_t>(in.lineNumber())))
                    .what();
        if (frameEnd == size) {
            progress.setDone(size);
            return;
        }
    }
}

ParticleFrame LammpsDumpFormat::parse(std::string_view bytes, const FrameIndexEntry& entry,
                                      const std::string& displayName) const {
    LineReader lines(bytes, entry.firstLine, displayName);
    HeaderReader headerReader(displayName, entry.offset == 0);
    bool complete = false;
    while (!complete) {
        const std::string_view line = lines.require("the frame's " + headerReader.expecting());
        complete = headerReader.feed(line, lines.lineNumber());
    }
    const FrameHeader& header = headerReader.header();
    const Layout layout = layoutOf(header, displayName);

    const std::size_t start = std::min(lines.position(), bytes.size());
    const char* const begin = bytes.data() + start;
    const char* const end = bytes.data() + bytes.size();
    const std::uint64_t firstLine = header.columnsLine + 1;

    ParticleFrame frame;
    frame.timestep = header.timestep;
    frame.box = header.box;

    // A valid line holds at least one character and one separator per column. A count beyond
    // that must not be allocated for: then only the lines there are parsed (reporting a bad
    // one as usual), and the missing ones after them.
    std::uint64_t atoms = header.atomCount;
    const std::uint64_t maxAtoms = (static_cast<std::uint64_t>(end - begin) + 1) /
                                   (2 * static_cast<std::uint64_t>(layout.columns.size()));
    if (atoms > maxAtoms) {
        const auto newlines = static_cast<std::uint64_t>(std::count(begin, end, '\n'));
        atoms =
            std::min<std::uint64_t>(atoms, newlines + (end != begin && end[-1] != '\n' ? 1 : 0));
    }
    const auto n = static_cast<std::size_t>(atoms);
    resizeWithHugePages(frame.ids, n);
    resizeWithHugePages(frame.positions, n);
    resizeWithHugePages(frame.typeIndices, n);
    if (layout.velocities)
        resizeWithHugePages(frame.velocities, n);
    if (layout.images)
        resizeWithHugePages(frame.imageFlags, n);
    if (layout.molecules)
        resizeWithHugePages(frame.moleculeIds, n);
    frame.columns.resize(layout.floatNames.size());
    Output out{frame.ids.data(),
               frame.positions.data(),
               frame.velocities.data(),
               frame.moleculeIds.data(),
               frame.imageFlags.data(),
               frame.typeIndices.data(),
               {}};
    for (std::size_t k = 0; k < frame.columns.size(); ++k) {
        frame.columns[k].name = layout.floatNames[k];
        resizeWithHugePages(frame.columns[k].values, n);
        out.floats.push_back(frame.columns[k].values.data());
    }

    const std::vector<Run> runs =
        splitIntoRuns(begin, end, n, firstLine, options_.threads, options_.minBytesPerThread);
    const AtomParser parser(layout, header, out, displayName);
    std::vector<TypeTable> types(runs.size());
    std::vector<std::exception_ptr> errors(runs.size());
    const auto work = [&](std::size_t k) {
        try {
            parser.parse(runs[k], types[k]);
        } catch (...) {
            errors[k] = std::current_exception();
        }
    };
    {
        std::vector<std::jthread> helpers;
        for (std::size_t k = 1; k < runs.size(); ++k)
            helpers.emplace_back(work, k);
        work(0);
    }
    // The first failing run holds the first bad line: the same error as one thread gives.
    for (const std::exception_ptr& error : errors)
        if (error)
            std::rethrow_exception(error);
    if (n < header.atomCount)
        throwTooFewLines(header, displayName, n, firstLine + n);

    // Type names: sorted (numbers numerically, then names), the same for any split.
    std::vector<TypeKey> keys;
    for (const TypeTable& table : types)
        keys.insert(keys.end(), table.keys().begin(), table.keys().end());
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    for (const TypeKey& key : keys)
        frame.typeNames.push_back(key.numeric ? std::to_string(key.number) : key.name);
    for (std::size_t k = 0; k < runs.size(); ++k) {
        std::vector<std::uint32_t> global;
        bool identity = true;
        for (const TypeKey& key : types[k].keys()) {
            global.push_back(static_cast<std::uint32_t>(
                std::lower_bound(keys.begin(), keys.end(), key) - keys.begin()));
            identity = identity && global.back() == global.size() - 1;
        }
        if (identity)
            continue;
        for (std::size_t i = runs[k].first; i < runs[k].first + runs[k].count; ++i)
            frame.typeIndices[i] = global[frame.typeIndices[i]];
    }

    if (!layout.rowIds)
        checkUniqueIds(frame.ids, firstLine, displayName);
    ParticleShapes(frame).requireDrawable(displayName, firstLine);
    frame.notices = noticesOf(layout, header, displayName);
    return frame;
}

LengthUnit LammpsDumpFormat::lengthUnit(const ParticleFrame& first) const {
    const bool elements =
        !first.typeNames.empty() &&
        std::all_of(first.typeNames.begin(), first.typeNames.end(),
                    [](const std::string& name) { return elementOf(name) != nullptr; });
    return elements ? LengthUnit::Angstrom : LengthUnit::Sigma;
}

const LammpsDumpFormat& lammpsDumpFormat() {
    static const LammpsDumpFormat format(
        LammpsDumpFormat::Options{std::thread::hardware_concurrency() > 1 ? 2u : 1u});
    return format;
}

} // namespace coalesce::model::io
