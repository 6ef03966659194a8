#include "app/RenderCommand.h"

#include "app/CliSupport.h"
#include "app/FrameFilePattern.h"
#include "app/HeadlessPlatform.h"
#include "app/RenderSession.h"
#include "model/TypeDefaults.h"
#include "model/data/Error.h"
#include "model/io/TrajectoryOpener.h"
#include "views/ColourMap.h"
#include "views/Colouring.h"
#include "views/ParticleView.h"
#include "views/image/ImageFileWriter.h"
#include "views/render/OffscreenGlContext.h"

#include <QApplication>
#include <QImage>
#include <QSurfaceFormat>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <set>
#include <tuple>
#include <utility>

namespace coalesce::app {

const char kRenderUsage[] =
    "usage: coalesce render TRAJ_OR_SESSION (--frame N | --frames FIRST:LAST[:STEP]) --size WxH\n"
    "                       --out IMAGE [--colour-by COLUMN] [--transparent] [--bits 8|16]\n"
    "                       [--ao] [--ao-resolution CELLS] [--ao-strength S] [--depth-cueing]\n"
    "                       [--anti-aliasing msaa|fxaa|none]\n"
    "                       [--image-space-normals] [--velocity-arrows]\n"
    "  draws frame N (0-based) as the application shows it (type radii and colours, the\n"
    "  camera fitted to the data) and saves IMAGE as .png, .tif/.tiff, .exr (16-bit half\n"
    "  float, linear light) or .jpg, by its extension. --frames draws frames FIRST to LAST\n"
    "  (inclusive, every STEP-th) with one camera, into files named by IMAGE with its run of\n"
    "  '#' replaced by the zero-padded frame number (out/frame_####.png: out/frame_0007.png);\n"
    "  progress goes to stderr, Ctrl-C stops after the image being written. --transparent\n"
    "  leaves alpha 0 where nothing is drawn (not for .jpg); --bits 16 keeps 16 bits per\n"
    "  channel in .png and .tif. Sizes up to 32768 per side (drawn in tiles beyond the OpenGL\n"
    "  limits). --colour-by names a column or quantity as the colour menu does (e.g. vx,\n"
    "  speed, c_pe). --ao adds ambient occlusion: a density volume of CELLS along the data's\n"
    "  longest axis (default 64, 4 to 256) darkening by strength S (default 1, 0 to 10).\n"
    "  --depth-cueing fades particles towards the background with their distance.\n"
    "  --anti-aliasing smooths edges by 4x multisampling (msaa, the default), by FXAA over\n"
    "  the image (fxaa) or not at all (none).\n"
    "  --image-space-normals shades particles of a pixel or less with the normals of the\n"
    "  surface they form (deferred shading; larger ones keep their own).\n"
    "  --velocity-arrows draws an arrow from each particle along its velocity, at the scale\n"
    "  that makes the root-mean-square speed 3 radii of the largest particle long.\n"
    "  A session (*.coalesce-session) gives the trajectory (its current data set), the frame\n"
    "  (when neither --frame nor --frames is given), the camera, the colouring (unless\n"
    "  --colour-by; a cluster or track colouring takes the active run from its results file,\n"
    "  or computes it again when that is missing or stale) and the view switches (box,\n"
    "  legend, cluster ellipsoids, culling; --ao, --depth-cueing, --image-space-normals and\n"
    "  --velocity-arrows add to the session's; its slab, anti-aliasing and ambient occlusion\n"
    "  settings apply unless given here).\n"
    "  Needs OpenGL 4.5: an X server (xvfb-run works) or, with DISPLAY unset, Mesa's EGL.\n";

namespace {

// Tiled rendering makes any size possible; this keeps one image within a few GiB.
constexpr int kMaxImageSide = 32768;
// The view is never shown: its size only gives the camera fit the image's aspect ratio.
constexpr int kMaxWidgetSide = 1024;

struct FrameRange {
    std::size_t first = 0;
    std::size_t last = 0;
    std::size_t step = 1;
};

struct RenderOptions {
    std::string trajectory;
    std::optional<RenderedSession> session; // when the input is a session file
    std::optional<std::size_t> frame;
    std::optional<FrameRange> frames;
    int width = 0;
    int height = 0;
    std::string out;
    std::string colourBy;
    views::render::AmbientOcclusionSettings ambientOcclusion;
    bool depthCueing = false;
    views::AntiAliasing antiAliasing = views::AntiAliasing::Msaa;
    bool imageSpaceNormals = false;
    bool velocityArrows = false;
    views::image::ImageFileOptions file;
};

model::Error usageError(const std::string& message, const std::string& field = {},
                        const std::string& value = {}) {
    return model::Error(message, model::ErrorContext::inFile({}, field, value));
}

views::AntiAliasing parseAntiAliasing(const std::string& option, const std::string& value) {
    if (const auto mode = views::antiAliasingNamed(value))
        return *mode;
    throw usageError(option + " expects msaa, fxaa or none", option, value);
}

FrameRange parseFrameRange(const std::string& option, const std::string& value) {
    std::vector<std::string> parts{{}};
    for (const char c : value) {
        if (c == ':')
            parts.emplace_back();
        else
            parts.back().push_back(c);
    }
    FrameRange range;
    if ((parts.size() != 2 && parts.size() != 3) || !parseNumber(parts[0], range.first) ||
        !parseNumber(parts[1], range.last) ||
        (parts.size() == 3 && !parseNumber(parts[2], range.step)) || range.step == 0 ||
        range.first > range.last)
        throw usageError("expects FIRST:LAST[:STEP], frame indices from 0 with FIRST <= LAST "
                         "and STEP >= 1",
                         option, value);
    return range;
}

// The session's settings where the command line gave none; its switches add to the command
// line's.
void takeSessionSettings(RenderOptions& options, const std::set<std::string>& given) {
    namespace name = model::io::session_switch;
    const model::io::SessionView& view = options.session->view;
    options.trajectory = options.session->dataSet.trajectory.path;
    if (!options.frame && !options.frames)
        options.frame = options.session->dataSet.frame;
    if (!given.contains("--ao-resolution"))
        options.ambientOcclusion.resolution = view.occlusionResolution;
    if (!given.contains("--ao-strength"))
        options.ambientOcclusion.strength = view.occlusionStrength;
    if (!given.contains("--anti-aliasing"))
        options.antiAliasing =
            views::antiAliasingNamed(view.antiAliasing).value_or(options.antiAliasing);
    options.ambientOcclusion.enabled |= view.switchOr(name::kAmbientOcclusion, false);
    options.depthCueing |= view.switchOr(name::kDepthCueing, false);
    options.imageSpaceNormals |= view.switchOr(name::kImageSpaceNormals, false);
    options.velocityArrows |= view.switchOr(name::kVelocityArrows, false);
}

RenderOptions parseOptions(const std::vector<std::string>& arguments) {
    RenderOptions options;
    std::set<std::string> given; // the options with a value
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& a = arguments[i];
        if (a == "--ao") {
            options.ambientOcclusion.enabled = true;
            continue;
        }
        if (a == "--depth-cueing") {
            options.depthCueing = true;
            continue;
        }
        if (a == "--image-space-normals") {
            options.imageSpaceNormals = true;
            continue;
        }
        if (a == "--velocity-arrows") {
            options.velocityArrows = true;
            continue;
        }
        if (a == "--transparent") {
            options.file.transparent = true;
            continue;
        }
        if (!a.starts_with("--")) {
            if (!options.trajectory.empty())
                throw usageError("one trajectory only\n\n" + std::string(kRenderUsage), "TRAJ", a);
            options.trajectory = a;
            continue;
        }
        if (i + 1 >= arguments.size())
            throw usageError("option " + a + " needs a value\n\n" + kRenderUsage);
        const std::string& v = arguments[++i];
        given.insert(a);
        if (a == "--frame") {
            std::size_t frame = 0;
            if (!parseNumber(v, frame))
                throw usageError("--frame expects a frame index from 0", a, v);
            options.frame = frame;
        } else if (a == "--frames") {
            options.frames = parseFrameRange(a, v);
        } else if (a == "--size") {
            std::tie(options.width, options.height) = parseImageSize(a, v, kMaxImageSide);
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
        } else if (a == "--anti-aliasing") {
            options.antiAliasing = parseAntiAliasing(a, v);
        } else if (a == "--bits") {
            int bits = 0;
            if (!parseNumber(v, bits) || (bits != 8 && bits != 16))
                throw usageError("--bits expects 8 or 16", a, v);
            options.file.bitsPerChannel = bits;
        } else {
            throw usageError("unknown option " + a + "\n\n" + kRenderUsage);
        }
    }
    if (options.trajectory.ends_with(".coalesce-session")) {
        options.session = readRenderedSession(options.trajectory);
        takeSessionSettings(options, given);
    }
    if (options.trajectory.empty() || (!options.frame && !options.frames) || options.width == 0 ||
        options.out.empty())
        throw usageError(std::string("TRAJ_OR_SESSION, --frame (or --frames), --size and --out "
                                     "are required\n\n") +
                         kRenderUsage);
    if (options.frame && options.frames)
        throw usageError("--frame and --frames exclude each other: one image or a sequence");
    if (options.frames)
        FrameFilePattern{options.out};                        // throws without a placeholder
    views::image::ImageFileWriter(options.out, options.file); // throws for a bad name or depth
    return options;
}

// The colouring whose menu label is `name` (with `run`'s entries when given); throws naming
// `path` and `field` and listing the valid ones.
views::Colouring colouringNamed(const std::string& name, const model::ParticleFrame& frame,
                                const model::ClusterRun* run, const std::string& path,
                                const std::string& field) {
    std::string valid;
    for (const views::Colouring& colouring : views::Colouring::available(frame, run)) {
        if (colouring.label() == name)
            return colouring;
        valid += (valid.empty() ? "" : ", ") + colouring.label();
    }
    throw model::Error("cannot colour by '" + name + "'; this frame has: " + valid,
                       model::ErrorContext::inFile(path, field, name));
}

// The session's colouring of `frame`, with its colour map and vapour style.
views::Colouring sessionColouring(const RenderedSession& session, const model::ParticleFrame& frame,
                                  const model::ClusterRun* run) {
    views::Colouring colouring =
        colouringNamed(session.view.colourBy, frame, run, session.path, "view.colourBy");
    if (const auto kind = views::ColourMap::fromName(session.view.colourMap))
        colouring.map = views::ColourMap(*kind);
    for (const auto& [style, name] :
         {std::pair{views::VapourStyle::Show, "show"}, std::pair{views::VapourStyle::Dim, "dim"},
          std::pair{views::VapourStyle::Hide, "hide"}})
        if (session.view.vapour == name)
            colouring.vapour = style;
    return colouring;
}

// The session's camera, slab and the view switches the command line has none for.
void applySessionView(views::ParticleView& view, const model::io::SessionView& session) {
    namespace name = model::io::session_switch;
    view.setCameraState(session.camera);
    view.setShowBox(session.switchOr(name::kShowBox, view.showBox()));
    view.setBoxColouredByAxis(session.switchOr(name::kColourBoxAxes, view.boxColouredByAxis()));
    view.setShowLegend(session.switchOr(name::kShowLegend, view.showLegend()));
    view.setShowClusterEllipsoids(
        session.switchOr(name::kClusterEllipsoids, view.showClusterEllipsoids()));
    view.setOcclusionCulling(session.switchOr(name::kOcclusionCulling, view.occlusionCulling()));
    const model::io::SessionSlab& slab = session.slab;
    view.setSlab({slab.enabled, slab.axis, slab.from, slab.to});
}

void checkFrameIndex(const model::Trajectory& trajectory, std::size_t frame,
                     const RenderOptions& options) {
    if (frame >= trajectory.frameCount())
        throw model::Error("has " + std::to_string(trajectory.frameCount()) + " frames (0 to " +
                               std::to_string(trajectory.frameCount() - 1) + "), not frame " +
                               std::to_string(frame),
                           model::ErrorContext::inFile(options.trajectory,
                                                       options.frames ? "--frames" : "--frame",
                                                       std::to_string(frame)));
}

// The view that draws every image, never shown: sized to the image's aspect ratio (scaled
// down), so the camera fits the first frame as opening the file does. It draws through an
// offscreen context, which needs no X server on the EGL route.
class FrameRenderer {
public:
    // `run`: the session's active run, when its colouring needs one.
    FrameRenderer(const RenderOptions& options, const model::ParticleTypes& types,
                  std::shared_ptr<const model::ParticleFrame> first,
                  std::shared_ptr<const model::ClusterRun> run)
        : options_(options), gl_(views::ParticleView::defaultSurfaceFormat()) {
        view_.setParticleTypes(types);
        view_.setAmbientOcclusion(options.ambientOcclusion);
        view_.setDepthCueing(options.depthCueing);
        view_.setImageSpaceNormals(options.imageSpaceNormals);
        view_.setShowVelocityArrows(options.velocityArrows);
        if (options.session)
            applySessionView(view_, options.session->view); // before a fit
        view_.setClusterRun(run);
        view_.setFrame(first);
        if (!options.colourBy.empty())
            view_.setColouring(colouringNamed(options.colourBy, *first, run.get(),
                                              options.trajectory, "--colour-by"));
        else if (options.session && !options.session->view.colourBy.empty())
            view_.setColouring(sessionColouring(*options.session, *first, run.get()));
        view_.setAntiAliasing(options.antiAliasing);
        QObject::connect(&view_, &views::ParticleView::renderError,
                         [this](const QString& message) { glError_ = message; });
        const double shrink =
            std::min(1.0, double(kMaxWidgetSide) / std::max(options.width, options.height));
        view_.resize(std::max(1, int(std::lround(options.width * shrink))),
                     std::max(1, int(std::lround(options.height * shrink))));
        view_.drawOffscreenThrough(gl_.context(), gl_.surface());
        throwOnGlError();
    }

    // Draws `frame` and writes it to `path`; prints the line scripts read.
    void write(std::size_t index, std::shared_ptr<const model::ParticleFrame> frame,
               const std::string& path) {
        const views::image::ImageFileWriter writer(path, options_.file);
        view_.setFrame(frame);
        views::ImageRequest request;
        request.width = options_.width;
        request.height = options_.height;
        request.transparent = options_.file.transparent;
        request.sixteenBits = writer.wantsSixteenBits();
        const QImage image = view_.renderImage(request);
        throwOnGlError();
        writer.write(image);
        std::cout << path << ": frame " << index << " (timestep " << frame->timestep << "), "
                  << image.width() << "x" << image.height() << std::endl;
    }

private:
    void throwOnGlError() const {
        if (!glError_.isEmpty())
            throw model::Error("cannot render: " + glError_.toStdString());
    }

    const RenderOptions& options_;
    views::render::OffscreenGlContext gl_; // outlives the view
    views::ParticleView view_;
    QString glError_;
};

int render(const RenderOptions& options) {
    model::Trajectory trajectory;
    runWithProgress("indexing " + options.trajectory, [&](model::ProgressToken& token) {
        trajectory = model::io::openTrajectory(options.trajectory, token);
    });
    model::TypeDefaults().applyTo(trajectory.types);
    const std::shared_ptr<const model::ClusterRun> run =
        options.session && options.colourBy.empty() && options.session->coloursByClusters()
            ? activeRunOf(*options.session, trajectory)
            : nullptr;
    if (options.frame) {
        checkFrameIndex(trajectory, *options.frame, options);
        const auto frame = trajectory.frames->readFrame(*options.frame);
        FrameRenderer(options, trajectory.types, frame, run)
            .write(*options.frame, frame, options.out);
        return kExitOk;
    }

    const FrameRange range = *options.frames;
    checkFrameIndex(trajectory, range.last, options);
    const FrameFilePattern pattern(options.out);
    std::shared_ptr<const model::ParticleFrame> frame = trajectory.frames->readFrame(range.first);
    FrameRenderer renderer(options, trajectory.types, frame, run);
    const std::size_t count = (range.last - range.first) / range.step + 1;
    runWithProgress("rendering " + std::to_string(count) + " frames",
                    [&](model::ProgressToken& token) {
                        token.setTotal(count);
                        for (std::size_t k = 0; k < count; ++k) {
                            token.throwIfCancelled();
                            const std::size_t index = range.first + k * range.step;
                            if (k > 0)
                                frame = trajectory.frames->readFrame(index);
                            renderer.write(index, frame, pattern.fileFor(index));
                            token.setDone(k + 1);
                        }
                    });
    return kExitOk;
}

} // namespace

int runRenderCommand(int argc, char** argv) {
    QSurfaceFormat::setDefaultFormat(views::ParticleView::defaultSurfaceFormat());
    if (const int status = chooseHeadlessPlatform(); status != kExitOk)
        return status;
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
