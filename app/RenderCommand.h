#pragma once
// `coalesce render TRAJ --frame N --size WxH --out IMAGE [--colour-by COLUMN]`: one frame
// of a trajectory drawn by the application's 3D view (same types, colours and camera fit as
// opening it), saved as an image without a window. Needs OpenGL 4.5: an X server (xvfb-run)
// or, with none, Mesa's surfaceless EGL (app/HeadlessPlatform.h).

namespace coalesce::app {

// What `coalesce render --help` prints; its view settings part made from their table.
const char* renderUsage();

// argv[1] is "render".
int runRenderCommand(int argc, char** argv);

} // namespace coalesce::app
