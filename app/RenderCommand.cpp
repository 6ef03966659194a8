#include "app/RenderCommand.h"

#include "app/CliSupport.h"
#include "model/TypeDefaults.h"
#include "model/data/Error.h"
#include "model/io/TrajectoryOpener.h"
#include "views/Colouring.h"
#include "views/ParticleView.h"

#include <QApplication>
#include <QImage>
#include <QSurfaceFormat>
#include <iostream>
#include <tuple>

namespace coalesce::app {
namespace {

constexpr const char* kUsage =
    "usage: coalesce render TRAJ --frame N --size WxH --out IMAGE [--colour-by COLUMN] [--ao]\n"
    "                       [--ao-resolution CELLS] [--ao-strength S]\n"
    "  draws frame N (0-based) as the application shows it (type radii and colours, the\n"
    "  camera fitted to the data) and saves IMAGE (.png, .jpg, .bmp). --colour-by names a\n"
    "  column or quantity as the colour menu does (e.g. vx, speed, c_pe). --ao adds ambient\n"
    "  occlusion: a density volume of CELLS along the data's longest axis (default 64, 4 to\n"
    "  256) darkening by strength S (default 1, 0 to 10). Needs OpenGL 4.5 (an X server;\n"
    "  xvfb-run works).\n";

struct RenderOptions {
    std::string trajectory;
    std::size_t frame = 0;
    bool frameGiven = false;
    int width = 0;
    int height = 0;
    std::string out;
    std::string colourBy;
    views::render::AmbientOcclusionSettings ambientOcclusion;
};

model::Error usageError(const std::string& message, const std::string& field = {},
                        const std::string& value = {}) {
    return model::Error(message, model::ErrorContext::inFile({}, field, value));
}

RenderOptions parseOptions(const std::vector<std::string>& arguments) {
    RenderOptions options;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& a = arguments[i];
        if (a == "--ao") {
            options.ambientOcclusion.enabled = true;
            continue;
        }
        if (!a.starts_with("--")) {
            if (!options.trajectory.empty())
                throw usageError("one trajectory only\n\n" + std::string(kUsage), "TRAJ", a);
            options.trajectory = a;
            continue;
        }
        if (i + 1 >= arguments.size())
            throw usageError("option " + a + " needs a value\n\n" + kUsage);
        const std::string& v = arguments[++i];
        if (a == "--frame") {
            if (!parseNumber(v, options.frame))
                throw usageError("--frame expects a frame index from 0", a, v);
            options.frameGiven = true;
        } else if (a == "--size") {
            std::tie(options.width, options.height) = parseImageSize(a, v);
        } else if (a == "--out") {
            options.out = v;
        } else if (a == "--colour-by") {
            options.colourBy = v;
        } else if (a == "--ao-resolution") {
            using views::render::OcclusionVolume;
            int cells = 0;
            if (!parseNumber(v, cells) || cells < OcclusionVolume::kMinResolution ||
                cells > OcclusionVolume::kMaxResolution)
                throw usageError("--ao-resolution expects 4 to 256 cells", a, v);
            options.ambientOcclusion.resolution = cells;
        } else if (a == "--ao-strength") {
            double strength = 0.0;
            if (!parseNumber(v, strength) || !(strength >= 0.0) ||
                strength > views::render::AmbientOcclusionSettings::kMaxStrength)
                throw usageError("--ao-strength expects a number from 0 to 10", a, v);
            options.ambientOcclusion.strength = strength;
        } else {
            throw usageError("unknown option " + a + "\n\n" + kUsage);
        }
    }
    if (options.trajectory.empty() || !options.frameGiven || options.width == 0 ||
        options.out.empty())
        throw usageError(std::string("TRAJ, --frame, --size and --out are required\n\n") + kUsage);
    return options;
}

// The colouring whose menu label is `name`; throws listing the valid ones.
views::Colouring colouringNamed(const std::string& name, const model::ParticleFrame& frame,
                                const std::string& path) {
    std::string valid;
    for (const views::Colouring& colouring : views::Colouring::available(frame)) {
        if (colouring.label() == name)
            return colouring;
        valid += (valid.empty() ? "" : ", ") + colouring.label();
    }
    throw model::Error("cannot colour by '" + name + "'; this frame has: " + valid,
                       model::ErrorContext::inFile(path, "--colour-by", name));
}

int render(const RenderOptions& options) {
    model::Trajectory trajectory;
    runWithProgress("indexing " + options.trajectory, [&](model::ProgressToken& token) {
        trajectory = model::io::openTrajectory(options.trajectory, token);
    });
    if (options.frame >= trajectory.frameCount())
        throw model::Error("has " + std::to_string(trajectory.frameCount()) + " frames (0 to " +
                               std::to_string(trajectory.frameCount() - 1) + "), not frame " +
                               std::to_string(options.frame),
                           model::ErrorContext::inFile(options.trajectory, "--frame",
                                                       std::to_string(options.frame)));
    const auto frame = trajectory.frames->readFrame(options.frame);
    model::TypeDefaults().applyTo(trajectory.types);

    views::ParticleView view;
    view.setParticleTypes(trajectory.types);
    view.setFrame(frame);
    if (!options.colourBy.empty())
        view.setColouring(colouringNamed(options.colourBy, *frame, options.trajectory));
    view.setAmbientOcclusion(options.ambientOcclusion);
    QString glError;
    QObject::connect(&view, &views::ParticleView::renderError,
                     [&](const QString& message) { glError = message; });
    view.resize(options.width, options.height);
    // A widget needs its window to get an OpenGL context; this one is never mapped.
    view.setAttribute(Qt::WA_DontShowOnScreen);
    view.show();
    // The first paint learns the viewport and fits the camera to it (as the window's first
    // show does); the second is the picture.
    view.grabFramebuffer();
    const QImage image = view.grabFramebuffer();
    if (!glError.isEmpty())
        throw model::Error("cannot render: " + glError.toStdString());
    if (image.isNull() || !image.save(QString::fromStdString(options.out)))
        throw model::Error("cannot write the image (a .png, .jpg or .bmp name in a writable "
                           "folder)",
                           model::ErrorContext::inFile(options.out));
    std::cout << options.out << ": frame " << options.frame << " (timestep " << frame->timestep
              << "), " << image.width() << "x" << image.height() << "\n";
    return kExitOk;
}

} // namespace

bool isRenderInvocation(int argc, char** argv) {
    return argc >= 2 && std::string(argv[1]) == "render";
}

int runRenderCommand(int argc, char** argv) {
    QSurfaceFormat::setDefaultFormat(views::ParticleView::defaultSurfaceFormat());
    QApplication application(argc, argv);
    QApplication::setOrganizationName("Coalesce");
    QApplication::setApplicationName("coalesce");
    const QStringList all = QApplication::arguments();
    std::vector<std::string> arguments;
    for (qsizetype i = 2; i < all.size(); ++i)
        arguments.push_back(all[i].toStdString());
    return runParsed("render", arguments, &parseOptions, &render);
}

} // namespace coalesce::app
