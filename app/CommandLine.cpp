#include "app/CommandLine.h"

#include "app/AnalyzeCommand.h"
#include "app/CliSupport.h"
#include "app/ConvertCommand.h"
#include "app/CriteriaHelp.h"
#include "app/InfoCommand.h"

#include <QCoreApplication>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace coalesce::app {
namespace {

constexpr const char* kHelp =
    "Coalesce " COALESCE_VERSION " - explore molecular-dynamics trajectories and clusters\n"
    "\n"
    "usage:\n"
    "  coalesce [FILE...]                 open the desktop application (with these files)\n"
    "  coalesce info FILE [--json]        frames, particles, box, columns and types of FILE\n"
    "  coalesce convert IN OUT [--colour-by COLUMN]\n"
    "                                     write IN as MMPLD (OUT.mmpld) or as Coalesce's\n"
    "                                     indexed cache format (OUT.coalesce)\n"
    "  coalesce analyze TRAJ --criterion KIND:KEY=VALUE,... [--criterion ...] --out DIR\n"
    "                                     cluster criteria, tracks, flow groups and\n"
    "                                     nucleation observables of every frame, as CSV\n"
    "                                     tables in DIR/NAME/ (see `coalesce analyze`)\n"
    "  coalesce render TRAJ (--frame N | --frames FIRST:LAST[:STEP]) --size WxH --out IMAGE\n"
    "                  [--colour-by COLUMN] [--transparent] [--bits 8|16]\n"
    "                                     one frame or an image sequence as the 3D view\n"
    "                                     draws it, as PNG, TIFF, OpenEXR or JPEG (needs\n"
    "                                     OpenGL 4.5, e.g. under xvfb-run)\n"
    "  coalesce bench render --spheres N [--size WxH] [--frames F] [--scene random|crystal]\n"
    "                                     frame times of the sphere renderer offscreen\n"
    "                                     (needs OpenGL 4.5, e.g. under xvfb-run)\n"
    "  coalesce help criteria             every criterion and its parameters\n"
    "  coalesce --help | help             this text\n"
    "  coalesce --version                 the version\n"
    "\n"
    "Readable formats: LAMMPS text dump (also .gz), extended and plain XYZ, GROMACS .gro,\n"
    "MMPLD, Coalesce cache. Exit status: 0 on success, 1 on an error (the message on\n"
    "stderr names file, line and field), 2 on a usage error, 130 when interrupted.\n";

struct Subcommand {
    const char* name;
    int (*run)(const std::vector<std::string>&);
};

constexpr Subcommand kSubcommands[] = {
    {"info", runInfoCommand},
    {"convert", runConvertCommand},
    {"analyze", runAnalyzeCommand},
};

bool isHelp(const char* argument) {
    return std::strcmp(argument, "--help") == 0 || std::strcmp(argument, "-h") == 0 ||
           std::strcmp(argument, "help") == 0;
}

} // namespace

bool isHeadlessInvocation(int argc, char** argv) {
    if (argc < 2)
        return false;
    const char* first = argv[1];
    if (isHelp(first) || std::strcmp(first, "--version") == 0)
        return true;
    for (const Subcommand& command : kSubcommands)
        if (std::strcmp(first, command.name) == 0)
            return true;
    // Any other option is a mistake better reported on the terminal than in a window.
    return first[0] == '-';
}

int runCommandLine(int argc, char** argv) {
    // Qt Core only (no display needed): QStandardPaths for the cache directory.
    QCoreApplication application(argc, argv);
    QCoreApplication::setOrganizationName("Coalesce");
    QCoreApplication::setApplicationName("coalesce");

    const std::string first = argv[1];
    if (isHelp(first.c_str())) {
        if (argc > 2 && std::strcmp(argv[2], "criteria") == 0)
            std::cout << criteriaHelpText();
        else
            std::cout << kHelp;
        return kExitOk;
    }
    if (first == "--version") {
        std::cout << "coalesce " COALESCE_VERSION "\n";
        return kExitOk;
    }
    const std::vector<std::string> arguments(argv + 2, argv + argc);
    for (const Subcommand& command : kSubcommands)
        if (first == command.name)
            return guarded([&] { return command.run(arguments); });
    std::cerr << "coalesce: unknown option or subcommand '" << first << "'\n\n" << kHelp;
    return kExitUsage;
}

} // namespace coalesce::app
