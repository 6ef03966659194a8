// The one executable: `coalesce SUBCOMMAND ...` works headless (bench and render draw
// offscreen with OpenGL), anything else opens the GUI (with the files named on the command
// line).
#include "app/BenchRenderCommand.h"
#include "app/CommandLine.h"
#include "app/GuiMain.h"
#include "app/RenderCommand.h"
#include "model/io/FrameMemoryPolicy.h"

int main(int argc, char** argv) {
    coalesce::model::io::reuseFreedFrameMemory();
    if (coalesce::app::isBenchInvocation(argc, argv))
        return coalesce::app::runBenchCommand(argc, argv);
    if (coalesce::app::isRenderInvocation(argc, argv))
        return coalesce::app::runRenderCommand(argc, argv);
    if (coalesce::app::isHeadlessInvocation(argc, argv))
        return coalesce::app::runCommandLine(argc, argv);
    return coalesce::app::runGui(argc, argv);
}
