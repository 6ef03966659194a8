#pragma once
// What `coalesce ARGS...` asks for: a subcommand (headless; `coalesce NAME --help` prints its
// usage), --help / --version, the GUI with files that exist, or a usage error (exit 2).

#include <span>
#include <string_view>

namespace coalesce::app {

// One subcommand: its name, what `coalesce NAME --help` prints, and its entry point, which
// gets the whole argv (argv[1] is the name).
struct Subcommand {
    std::string_view name;
    const char* usage;
    int (*run)(int argc, char** argv);
};

// info, convert and analyze: Qt Core only, no display needed.
std::span<const Subcommand> coreSubcommands();

// Dispatches argv: to the one of `subcommands` (every subcommand there is) it names, to the
// help and version texts, or to `gui` with no arguments or when the first names an existing
// file. Anything else is a usage error naming the closest subcommand.
int runCommandLine(int argc, char** argv, std::span<const Subcommand> subcommands,
                   int (*gui)(int argc, char** argv));

} // namespace coalesce::app
