#pragma once
// `coalesce diagram SESSION_OR_RUN --out FILE.svg|FILE.pdf|FILE.png`: a run's evolution diagram
// (ARCHITECTURE.md §7) drawn as the Evolution dock draws it, without a window, and one JSON line
// on stdout saying what it holds and how well its layout does (tracks, flow_groups,
// tracks_drawn, crossings_weighted, layout_seconds). Paints with QPainter on Qt's offscreen
// platform: needs neither a display nor OpenGL.

namespace coalesce::app {

extern const char kDiagramUsage[];

// argv[1] is "diagram".
int runDiagramCommand(int argc, char** argv);

} // namespace coalesce::app
