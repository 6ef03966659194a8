#pragma once
// Starts the desktop application; files named on the command line are opened. Where no
// window can open (no display) it says so and returns kExitError instead.

namespace coalesce::app {

int runGui(int argc, char** argv);

} // namespace coalesce::app
