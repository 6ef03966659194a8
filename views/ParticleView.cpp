#include "views/ParticleView.h"

#include "model/data/Error.h"
#include "model/data/ParticleShapes.h"
#include "views/AxesGizmo.h"
#include "views/ColourLegend.h"
#include "views/render/ArrowRenderer.h"
#include "views/render/BoxOutlineRenderer.h"
#include "views/render/DeferredShading.h"
#include "views/render/FxaaPass.h"
#include "views/render/GlDebug.h"
#include "views/render/InstancedGlyphs.h"
#include "views/render/OffscreenTarget.h"
#include "views/render/ReducedResolutionTarget.h"
#include "views/render/SelectionHalo.h"
#include "views/render/SingleSampleTarget.h"
#include "views/render/SphereRenderer.h"
#include "views/render/TileGrid.h"

#include <QElapsedTimer>
#include <QLocale>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QOpenGLFunctions_4_5_Core>
#include <QOpenGLVersionFunctionsFactory>
#include <QPainter>
#include <QRubberBand>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

// Q_INIT_RESOURCE must be used outside any namespace; the shaders live in a static library.
static void initShaderResources() {
    Q_INIT_RESOURCE(shaders);
}

namespace coalesce::views {
namespace {

// Motion ends when no camera event came for this long; then a full-quality frame follows.
constexpr int kRefineAfterMs = 250;
constexpr float kBoxLineWidth = 1.6f; // logical pixels
// Offscreen images are rendered in tiles of at most this side: a 2048² tile with 4 samples
// of 16-bit colour and depth-stencil takes 200 MB, enough for software rasterisers.
constexpr int kMaxTileSide = 2048;

constexpr int kHoverDelayMs = 300; // the mouse rests this long before the tooltip shows
constexpr float kHaloWidth = 2.5f; // logical pixels

} // namespace

ParticleView::ParticleView(QWidget* parent)
    : QOpenGLWidget(parent), legend_(std::make_unique<ColourLegend>()) {
    initShaderResources();
    setFocusPolicy(Qt::StrongFocus);
    refineTimer_ = new QTimer(this);
    refineTimer_->setSingleShot(true);
    refineTimer_->setInterval(kRefineAfterMs);
    connect(refineTimer_, &QTimer::timeout, this, [this] {
        moving_ = false;
        update();
    });
    setMouseTracking(true); // hover
    hoverTimer_ = new QTimer(this);
    hoverTimer_->setSingleShot(true);
    hoverTimer_->setInterval(kHoverDelayMs);
    connect(hoverTimer_, &QTimer::timeout, this, &ParticleView::showHoverTooltip);
    rubberBand_ = new QRubberBand(QRubberBand::Rectangle, this);
    setStatusTip(tr("Click: pick a particle · Ctrl+click: add or remove one · Ctrl+drag: select "
                    "the particles whose centres lie in the box · drag: orbit · Shift+drag or "
                    "right drag: pan · wheel: zoom"));
}

ParticleView::~ParticleView() {
    // Before ~QOpenGLWidget destroys the context: its aboutToBeDestroyed must not reach
    // this half-destroyed object (releaseGl() disconnects).
    if (glContext()) {
        makeGlCurrent();
        releaseGl();
        doneGlCurrent();
    }
}

QSurfaceFormat ParticleView::defaultSurfaceFormat() {
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(4, 5);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    // Multisampling anti-aliases the sphere silhouettes (analytic sample masks) and the
    // box lines; shading still runs once per pixel.
    format.setSamples(4);
    format.setOption(QSurfaceFormat::DebugContext);
    return format;
}

void ParticleView::setFrame(std::shared_ptr<const model::ParticleFrame> frame) {
    if (frame == frame_)
        return; // frames are immutable: same pointer, same content
    frame_ = std::move(frame);
    updateBounds();
    rebuildColours();
    geometryDirty_ = coloursDirty_ = boxDirty_ = true;
    hovered_.reset(); // an index of the old frame
    mapSelectedIds();
    if (!initialFitDone_ && (hasParticleBounds_ || hasBox())) {
        initialFitDone_ = true;
        fitToData();
    }
    update();
}

void ParticleView::setParticleTypes(const model::ParticleTypes& types) {
    if (types == types_)
        return;
    types_ = types;
    updateBounds();
    rebuildColours();
    geometryDirty_ = coloursDirty_ = true;
    update();
}

void ParticleView::setColouring(const Colouring& colouring) {
    if (colouring == colouring_)
        return;
    colouring_ = colouring;
    rebuildColours();
    coloursDirty_ = true;
    update();
}

void ParticleView::setClusterRun(std::shared_ptr<const model::ClusterRun> run) {
    if (run == clusterRun_)
        return; // runs are immutable: same pointer, same content
    clusterRun_ = std::move(run);
    rebuildColours();
    coloursDirty_ = true;
    update();
}

void ParticleView::setViewSettings(const model::ViewSettings& settings) {
    const model::ViewSettings old = std::exchange(settings_, settings);
    if (old == settings)
        return;
    // What a repaint alone does not bring up to date.
    if (old.clusterEllipsoids != settings.clusterEllipsoids) {
        rebuildColours();
        coloursDirty_ = true;
    }
    if (old.velocityArrows != settings.velocityArrows)
        arrowsDirty_ = true;
    if (old.colourBoxAxes != settings.colourBoxAxes)
        boxDirty_ = true;
    if (ambientOcclusion() != render::AmbientOcclusionSettings{old.ambientOcclusion,
                                                               old.occlusionResolution,
                                                               old.occlusionStrength})
        geometryDirty_ = true; // the volume is built from the uploaded spheres
    update();
    Q_EMIT viewSettingsChanged();
}

void ParticleView::setSlab(const Slab& slab) {
    Slab valid = slab;
    valid.axis = std::clamp(slab.axis, 0, 2);
    valid.from = std::isfinite(slab.from) ? std::clamp(slab.from, 0.0, 1.0) : 0.0;
    valid.to = std::isfinite(slab.to) ? std::clamp(slab.to, valid.from, 1.0) : 1.0;
    if (valid == slab_)
        return;
    slab_ = valid;
    geometryDirty_ = true;
    update();
}

render::DepthCueing ParticleView::depthCueingFor(const Camera& camera) const {
    render::DepthCueing cueing;
    const std::vector<glm::dvec3> corners = dataCorners();
    if (!settings_.depthCueing || corners.empty())
        return cueing;
    double nearest = std::numeric_limits<double>::infinity(), farthest = -nearest;
    for (const glm::dvec3& corner : corners) {
        const double depth = glm::dot(corner - camera.eye(), camera.forward());
        nearest = std::min(nearest, depth);
        farthest = std::max(farthest, depth);
    }
    cueing.enabled = true;
    cueing.colour = {float(background_.redF()), float(background_.greenF()),
                     float(background_.blueF())};
    cueing.nearDepth = float(std::max(nearest, 0.0));
    cueing.farDepth = float(std::max(farthest, 0.0));
    return cueing;
}

render::DeferredShading* ParticleView::deferredShading() {
    if (!settings_.imageSpaceNormals)
        return nullptr;
    if (!deferred_) {
        try {
            deferred_ = std::make_unique<render::DeferredShading>(*gl_);
        } catch (const model::Error& error) {
            settings_.imageSpaceNormals = false; // reported once; the forward path draws meanwhile
            Q_EMIT renderError(QString::fromStdString(error.what()));
            Q_EMIT viewSettingsChanged();
            return nullptr;
        }
    }
    return deferred_.get();
}

render::SphereRenderer::Statistics ParticleView::renderStatistics() const {
    return spheres_ ? spheres_->statistics() : render::SphereRenderer::Statistics{};
}

QString ParticleView::statisticsText() const {
    const render::SphereRenderer::Statistics s = renderStatistics();
    const QLocale locale;
    const auto number = [&](std::size_t n) { return locale.toString(qulonglong(n)); };
    const auto ms = [](double milliseconds) { return QString::number(milliseconds, 'f', 1); };
    const std::size_t spheres = spheres_ ? spheres_->count() : 0;
    QString text = tr("spheres %1 of %2").arg(number(s.spheresDrawn), number(spheres));
    if (s.spheresShaded)
        text += tr(", %1 shaded").arg(number(*s.spheresShaded));
    if (settings_.occlusionCulling && s.cells > 1) {
        text += tr(" · cells %1 of %2 (%3 %) · occluders %4")
                    .arg(number(s.cellsDrawn), number(s.cells))
                    .arg(100.0 * double(s.cellsDrawn) / double(s.cells), 0, 'f', 0)
                    .arg(number(s.occluderSpheres));
        const auto& t = s.milliseconds;
        text += tr(" · ms: occluders %1, pyramid %2, cells %3, shading %4")
                    .arg(ms(t.occluders), ms(t.pyramid), ms(t.cells), ms(t.shading));
    } else {
        text += settings_.occlusionCulling ? tr(" · culling: one cell") : tr(" · culling off");
    }
    if (lastDetail_.pixelScale > 1.0 || lastDetail_.sphereFraction < 1.0)
        text += tr(" · moving: 1/%1 resolution, %2 % of spheres")
                    .arg(lastDetail_.pixelScale, 0, 'f', 2)
                    .arg(100.0 * lastDetail_.sphereFraction, 0, 'f', 1);
    return text + tr(" · total %1 ms").arg(ms(sphereMilliseconds_));
}

void ParticleView::setAmbientOcclusion(const render::AmbientOcclusionSettings& settings) {
    model::ViewSettings changed = settings_;
    changed.ambientOcclusion = settings.enabled;
    changed.occlusionResolution = settings.resolution;
    changed.occlusionStrength = settings.strength;
    setViewSettings(changed);
}

render::AmbientOcclusionSettings ParticleView::ambientOcclusion() const {
    return {settings_.ambientOcclusion, settings_.occlusionResolution, settings_.occlusionStrength};
}

void ParticleView::setFrameBudget(double milliseconds) {
    detail_.setBudget(milliseconds);
    update();
}

void ParticleView::noteMotion() {
    moving_ = true;
    refineTimer_->start();
}

void ParticleView::setBackgroundColour(const QColor& colour) {
    background_ = colour;
    if (colouring_.usesClusters() && colouring_.vapour == VapourStyle::Dim) {
        rebuildColours(); // dimmed vapour is blended towards the background
        coloursDirty_ = true;
    }
    update();
}

void ParticleView::setProjection(Projection projection) {
    if (projection == camera_.projection())
        return;
    camera_.setProjection(projection);
    changeCamera();
}

void ParticleView::fitToData() {
    fitCamera();
    changeCamera();
}

void ParticleView::fitToNextData() {
    initialFitDone_ = false;
}

void ParticleView::setViewPreset(ViewPreset preset) {
    camera_.setPreset(preset);
    fitCamera();
    changeCamera();
}

void ParticleView::fitCamera() {
    const auto corners = dataCorners();
    if (corners.empty())
        return;
    camera_.fit(corners);
    refitOnResize_ = !viewportKnown_;
}

void ParticleView::setCameraState(const CameraState& state) {
    initialFitDone_ = true;
    refitOnResize_ = false;
    camera_.setState(state);
    changeCamera();
}

void ParticleView::changeCamera() {
    update();
    Q_EMIT cameraChanged();
}

bool ParticleView::hasBox() const {
    if (!frame_ || frame_->box.isEmpty())
        return false;
    const model::Box& box = frame_->box;
    const glm::dvec3 far = box.origin() + box.cellVector(0) + box.cellVector(1) + box.cellVector(2);
    return std::isfinite(box.volume()) && std::isfinite(glm::dot(far, far)) &&
           std::isfinite(glm::dot(box.origin(), box.origin()));
}

std::size_t ParticleView::drawnCount() const {
    // A published frame satisfies validate(); the minimum guards against one that does not.
    return frame_ ? std::min(frame_->positions.size(), frame_->typeIndices.size()) : 0;
}

std::vector<model::ParticleType> ParticleView::frameTypes() const {
    std::vector<model::ParticleType> out;
    if (!frame_)
        return out;
    out.reserve(frame_->typeNames.size());
    for (std::size_t i = 0; i < frame_->typeNames.size(); ++i) {
        const std::string& name = frame_->typeNames[i];
        const auto index = types_.find(name);
        out.push_back(index ? types_[*index]
                            : model::ParticleTypes::defaultsFor(name, i, types_.lengthUnit(),
                                                                frame_->typeElement(i)));
    }
    return out;
}

void ParticleView::updateBounds() {
    maxRadius_ = 0.0;
    for (const auto& type : frameTypes())
        if (std::isfinite(type.radius))
            maxRadius_ = std::max(maxRadius_, type.radius);
    if (frame_) {
        // Radii and shapes from the file: the readers checked they are finite and >= 0.
        const model::ParticleShapes shapes(*frame_);
        for (std::size_t i = 0; i < drawnCount(); ++i) {
            if (shapes.hasRadii())
                maxRadius_ = std::max(maxRadius_, double(shapes.radius(i)));
            if (shapes.hasEllipsoids()) {
                const glm::vec3 axes = shapes.semiAxes(i);
                maxRadius_ = std::max(maxRadius_, double(std::max({axes.x, axes.y, axes.z})));
            }
        }
    }
    // Bounds of the finite positions only: one "nan" must not take the camera with it.
    hasParticleBounds_ = false;
    particleLow_ = particleHigh_ = glm::dvec3(0.0);
    for (std::size_t i = 0; i < drawnCount(); ++i) {
        const glm::dvec3& p = frame_->positions[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            continue;
        particleLow_ = hasParticleBounds_ ? glm::min(particleLow_, p) : p;
        particleHigh_ = hasParticleBounds_ ? glm::max(particleHigh_, p) : p;
        hasParticleBounds_ = true;
    }
    if (hasBox())
        dataOffset_ = frame_->box.centre();
    else
        dataOffset_ = 0.5 * (particleLow_ + particleHigh_);

    const auto corners = dataCorners();
    if (corners.empty()) {
        camera_.setSceneBounds(glm::dvec3(-1.0), glm::dvec3(1.0));
        return;
    }
    glm::dvec3 low = corners.front(), high = corners.front();
    for (const auto& c : corners) {
        low = glm::min(low, c);
        high = glm::max(high, c);
    }
    camera_.setSceneBounds(low, high);
}

std::vector<glm::dvec3> ParticleView::dataCorners() const {
    std::vector<glm::dvec3> out;
    if (!frame_)
        return out;
    if (hasBox()) {
        const auto corners = frame_->box.corners();
        out.assign(corners.begin(), corners.end());
    }
    if (hasParticleBounds_) {
        const glm::dvec3 low = particleLow_ - maxRadius_, high = particleHigh_ + maxRadius_;
        for (int i = 0; i < 8; ++i)
            out.emplace_back(i & 1 ? high.x : low.x, i & 2 ? high.y : low.y,
                             i & 4 ? high.z : low.z);
    }
    return out;
}

void ParticleView::rebuildShownSpheres() {
    std::vector<float> radii;
    for (const auto& type : frameTypes())
        radii.push_back(std::isfinite(type.radius) ? static_cast<float>(type.radius) : 0.0f);
    // The slab's bounds along its axis, from the data's extent; everything without a slab.
    double slabLow = -std::numeric_limits<double>::infinity(), slabHigh = -slabLow;
    if (slab_.enabled) {
        const std::vector<glm::dvec3> corners = dataCorners();
        double low = std::numeric_limits<double>::infinity(), high = -low;
        for (const glm::dvec3& c : corners) {
            low = std::min(low, c[slab_.axis]);
            high = std::max(high, c[slab_.axis]);
        }
        if (low <= high) {
            slabLow = low + slab_.from * (high - low);
            slabHigh = low + slab_.to * (high - low);
        }
    }
    std::vector<glm::vec4>& spheres = shownSpheres_;
    spheres.resize(drawnCount());
    // A radius or diameter column sizes each particle; the type's radius is the default.
    const model::ParticleShapes shapes =
        frame_ ? model::ParticleShapes(*frame_) : model::ParticleShapes();
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        const glm::dvec3& p = frame_->positions[i];
        const std::uint32_t type = frame_->typeIndices[i];
        // Radius 0 hides what the shaders cannot place (a "nan" in the dump) or size, hidden
        // vapour, and what lies outside the slab.
        const bool finite = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
        const bool shown = finite && type < radii.size() && (i >= hidden_.size() || !hidden_[i]) &&
                           p[slab_.axis] >= slabLow && p[slab_.axis] <= slabHigh;
        const float radius = shapes.hasRadii() ? shapes.radius(i) : radii[type];
        spheres[i] =
            glm::vec4(glm::vec3(finite ? p - dataOffset_ : glm::dvec3(0.0)), shown ? radius : 0.0f);
    }
    particleEllipsoids_ = frame_ ? takeParticleEllipsoids(*frame_, spheres) : ParticleEllipsoids{};
    haloDirty_ = arrowsDirty_ = true;
}

void ParticleView::rebuildVelocityArrows() {
    velocityArrows_ = settings_.velocityArrows && frame_
                          ? velocityArrows(particleEllipsoids_.withBoundingSpheres(shownSpheres_),
                                           frame_->velocities, packedColours_)
                          : VelocityArrows{};
}

void ParticleView::uploadGeometry() {
    rebuildShownSpheres();
    const std::vector<glm::vec4>& spheres = shownSpheres_;
    spheres_->setSpheres(spheres);
    if (settings_.ambientOcclusion && hasParticleBounds_)
        occlusion_->upload(render::OcclusionVolume(spheres, glm::vec3(particleLow_ - dataOffset_),
                                                   glm::vec3(particleHigh_ - dataOffset_),
                                                   settings_.occlusionResolution));
    else
        occlusion_->upload({});
    occlusion_->setStrength(float(settings_.occlusionStrength));
}

void ParticleView::initializeGL() {
    initializeGl(*context());
}

void ParticleView::drawOffscreenThrough(QOpenGLContext& context, QSurface& surface) {
    offscreenContext_ = &context;
    offscreenSurface_ = &surface;
    makeGlCurrent();
    initializeGl(context);
    // What a shown view learns from its first resize: the viewport, and a fit made before it.
    resizeGL(width(), height());
    doneGlCurrent();
}

QOpenGLContext* ParticleView::glContext() const {
    return offscreenContext_ ? offscreenContext_ : context();
}

void ParticleView::makeGlCurrent() {
    if (offscreenContext_)
        offscreenContext_->makeCurrent(offscreenSurface_);
    else
        makeCurrent();
}

void ParticleView::doneGlCurrent() {
    if (offscreenContext_)
        offscreenContext_->doneCurrent();
    else
        doneCurrent();
}

GLuint ParticleView::hostFramebuffer() const {
    return offscreenContext_ ? offscreenContext_->defaultFramebufferObject()
                             : defaultFramebufferObject();
}

void ParticleView::initializeGl(QOpenGLContext& context) {
    connect(&context, &QOpenGLContext::aboutToBeDestroyed, this, [this] {
        makeGlCurrent();
        releaseGl();
        doneGlCurrent();
    });

    const QSurfaceFormat format = context.format();
    gl_ = QOpenGLVersionFunctionsFactory::get<QOpenGLFunctions_4_5_Core>(&context);
    if (!gl_ || !gl_->initializeOpenGLFunctions()) {
        gl_ = nullptr;
        Q_EMIT renderError(QStringLiteral("OpenGL 4.5 core profile unavailable (the context "
                                          "offers %1.%2): the 3D view stays empty")
                               .arg(format.majorVersion())
                               .arg(format.minorVersion()));
        return;
    }
    glRendererInfo_ =
        QStringLiteral("OpenGL %1 (%2, %3)")
            .arg(QString::fromLatin1(reinterpret_cast<const char*>(gl_->glGetString(GL_VERSION))),
                 QString::fromLatin1(reinterpret_cast<const char*>(gl_->glGetString(GL_RENDERER))),
                 QString::fromLatin1(reinterpret_cast<const char*>(gl_->glGetString(GL_VENDOR))));
    Q_EMIT glInfo(glRendererInfo_);

    glDebug_ = std::make_unique<render::GlDebug>(
        [this](const QString& message) { Q_EMIT renderError(message); },
        [this](const QString& message) { Q_EMIT glInfo(message); });
    glDebug_->start();

    try {
        spheres_ = std::make_unique<render::SphereRenderer>(*gl_);
        ellipsoids_ = std::make_unique<render::EllipsoidRenderer>(*gl_);
        particleEllipsoidRenderer_ = std::make_unique<render::EllipsoidRenderer>(*gl_);
        arrows_ = std::make_unique<render::ArrowRenderer>(*gl_);
        boxOutline_ = std::make_unique<render::BoxOutlineRenderer>(*gl_);
        reduced_ = std::make_unique<render::ReducedResolutionTarget>(*gl_);
        occlusion_ = std::make_unique<render::OcclusionTexture>(*gl_);
        spheres_->setAmbientOcclusion(occlusion_.get());
        halo_ = std::make_unique<render::SelectionHalo>(*gl_);
        fxaa_ = std::make_unique<render::FxaaPass>(*gl_);
    } catch (const model::Error& error) {
        spheres_.reset();
        ellipsoids_.reset();
        particleEllipsoidRenderer_.reset();
        arrows_.reset();
        boxOutline_.reset();
        reduced_.reset();
        occlusion_.reset();
        halo_.reset();
        fxaa_.reset();
        Q_EMIT renderError(QString::fromStdString(error.what()));
    }
    geometryDirty_ = coloursDirty_ = boxDirty_ = ellipsoidsDirty_ = arrowsDirty_ = haloDirty_ =
        true;
}

bool ParticleView::hasRenderers() const {
    return spheres_ && ellipsoids_ && particleEllipsoidRenderer_ && arrows_ && boxOutline_ &&
           reduced_ && occlusion_ && halo_ && fxaa_;
}

void ParticleView::drawSpheres(GLuint framebuffer) {
    const bool reduce = moving_ && detail_.enabled();
    lastDetail_ = reduce ? detail_.detail() : render::DetailController::Detail{};
    QElapsedTimer timer;
    timer.start();
    render::drawSpheresAtDetail(*spheres_, *reduced_, deferredShading(), camera_, dataOffset_,
                                lastDetail_, framebuffer, background_);
    // Frame times need the GPU finished; without a budget to keep, only for the statistics.
    if (reduce || settings_.statistics) {
        gl_->glFinish();
        sphereMilliseconds_ = double(timer.nsecsElapsed()) * 1e-6;
    }
    if (reduce)
        detail_.frameTook(sphereMilliseconds_);
}

void ParticleView::releaseGl() {
    sceneTarget_.reset();
    fxaa_.reset();
    halo_.reset();
    deferred_.reset();
    reduced_.reset();
    spheres_.reset();
    occlusion_.reset();
    ellipsoids_.reset();
    particleEllipsoidRenderer_.reset();
    arrows_.reset();
    boxOutline_.reset();
    glDebug_.reset();
    gl_ = nullptr;
    disconnect(glContext(), &QOpenGLContext::aboutToBeDestroyed, this, nullptr);
}

void ParticleView::resizeGL(int width, int height) {
    const qreal ratio = devicePixelRatioF();
    camera_.setViewport(static_cast<int>(std::lround(width * ratio)),
                        static_cast<int>(std::lround(height * ratio)));
    viewportKnown_ = true;
    if (refitOnResize_)
        fitToData();
}

void ParticleView::paintGL() {
    if (!gl_) {
        // No 4.5 core context (reported once): show the background rather than garbage.
        QOpenGLFunctions* f = context()->functions();
        f->glClearColor(background_.redF(), background_.greenF(), background_.blueF(), 1.0f);
        f->glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        return;
    }
    resetGlState();
    const int viewWidth = camera_.viewportWidth(), viewHeight = camera_.viewportHeight();
    const bool ready = hasRenderers();
    const GLuint scene =
        ready ? bindSceneTarget(viewWidth, viewHeight) : defaultFramebufferObject();
    gl_->glViewport(0, 0, viewWidth, viewHeight);
    gl_->glClearColor(background_.redF(), background_.greenF(), background_.blueF(), 1.0f);
    gl_->glClearDepth(1.0);
    gl_->glDepthMask(GL_TRUE);
    gl_->glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (ready) {
        uploadChanges();
        spheres_->setCulling(settings_.occlusionCulling);
        spheres_->setTimeStages(settings_.statistics);
        spheres_->setDepthCueing(depthCueingFor(camera_));
        drawSpheres(scene);
        drawOverSpheres(camera_, kBoxLineWidth * static_cast<float>(devicePixelRatioF()), scene);
        // Halos and box lines belong to the scene, so FXAA smooths them like the silhouettes;
        // the QPainter overlays below come after it: Qt anti-aliases their lines and text
        // itself, and FXAA would only soften the text.
        if (sceneTarget_) {
            gl_->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
            fxaa_->draw(sceneTarget_->colour(), viewWidth, viewHeight,
                        settings_.antiAliasing == AntiAliasing::Fxaa);
        }
    }
    if (settings_.showAxes && frame_ &&
        (drawnCount() > 0 || hasBox())) { // nothing to orient without data
        QPainter painter(this);
        AxesGizmo::paint(painter, rect(), camera_);
    }
    if (settings_.showLegend && !legend_->isEmpty()) {
        QPainter painter(this);
        legend_->paint(painter, rect());
    }
    if (settings_.statistics) {
        QPainter painter(this);
        const QString text = statisticsText();
        const QRect box = painter.fontMetrics().boundingRect(text).adjusted(-6, -4, 6, 4);
        const QRect placed = box.translated(8 - box.left(), height() - 8 - box.bottom());
        painter.fillRect(placed, QColor(0, 0, 0, 160));
        painter.setPen(Qt::white);
        painter.drawText(placed, Qt::AlignCenter, text);
    }
}

GLuint ParticleView::bindSceneTarget(int width, int height) {
    if (settings_.antiAliasing != AntiAliasing::Msaa) {
        const int w = std::max(width, 1), h = std::max(height, 1);
        try {
            if (!sceneTarget_ || sceneTarget_->width() != w || sceneTarget_->height() != h)
                sceneTarget_ = std::make_unique<render::SingleSampleTarget>(*gl_, w, h, false);
            sceneTarget_->bind(w, h);
            return sceneTarget_->framebuffer();
        } catch (const model::Error& error) {
            settings_.antiAliasing = AntiAliasing::Msaa; // reported once, not every frame
            Q_EMIT renderError(QString::fromStdString(error.what()) +
                               tr("; multisampling instead"));
            Q_EMIT viewSettingsChanged();
        }
    }
    sceneTarget_.reset(); // its memory is not kept while unused
    gl_->glBindFramebuffer(GL_FRAMEBUFFER, defaultFramebufferObject());
    return defaultFramebufferObject();
}

void ParticleView::resetGlState() {
    gl_->glEnable(GL_MULTISAMPLE);
    for (const GLenum capability :
         {GL_SCISSOR_TEST, GL_STENCIL_TEST, GL_BLEND, GL_CULL_FACE, GL_SAMPLE_ALPHA_TO_COVERAGE})
        gl_->glDisable(capability);
    gl_->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

void ParticleView::uploadChanges() {
    if (geometryDirty_ || coloursDirty_) { // the particle ellipsoids carry their colours
        if (geometryDirty_)
            uploadGeometry();
        particleEllipsoids_.colour(packedColours_);
        particleEllipsoidRenderer_->setEllipsoids(particleEllipsoids_.ellipsoids);
        geometryDirty_ = false;
    }
    if (coloursDirty_) {
        spheres_->setColours(packedColours_);
        coloursDirty_ = false;
    }
    if (ellipsoidsDirty_) {
        ellipsoids_->setEllipsoids(clusterGlyphs_.ellipsoids());
        ellipsoidsDirty_ = false;
    }
    if (arrowsDirty_) { // after the geometry: built from the shown spheres
        rebuildVelocityArrows();
        arrows_->setArrows(velocityArrows_.arrows);
        arrowsDirty_ = false;
    }
    if (haloDirty_) {
        uploadHalo();
        haloDirty_ = false;
    }
    if (boxDirty_) {
        boxOutline_->setBox(hasBox() ? frame_->box : model::Box(), dataOffset_,
                            settings_.colourBoxAxes);
        boxDirty_ = false;
    }
}

void ParticleView::drawScene(const Camera& camera, float boxLineWidthPixels) {
    spheres_->setCulling(settings_.occlusionCulling);
    spheres_->setDepthCueing(depthCueingFor(camera));
    spheres_->setDetail(1.0);
    render::drawShadedSpheres(*spheres_, deferredShading(), camera, dataOffset_);
    // Halos mark the selection for the eye, not for images.
    drawOverSpheres(camera, boxLineWidthPixels, std::nullopt);
}

void ParticleView::drawOverSpheres(const Camera& camera, float boxLineWidthPixels,
                                   std::optional<GLuint> haloFramebuffer) {
    const render::DepthCueing cueing = depthCueingFor(camera);
    ellipsoids_->draw(camera, dataOffset_, cueing, occlusion_.get());
    particleEllipsoidRenderer_->draw(camera, dataOffset_, cueing, occlusion_.get());
    arrows_->draw(camera, dataOffset_, cueing, occlusion_.get());
    // After everything with depth that may hide a selected sphere, before the box lines.
    if (haloFramebuffer) {
        halo_->setWidth(kHaloWidth * static_cast<float>(devicePixelRatioF()));
        halo_->draw(camera, dataOffset_, *haloFramebuffer);
    }
    if (settings_.showBox)
        boxOutline_->draw(camera, dataOffset_, boxLineWidthPixels);
}

QImage ParticleView::renderImage(const ImageRequest& request) {
    if (!gl_ || !hasRenderers())
        throw model::Error("cannot render an image: the 3D view has no working OpenGL 4.5 "
                           "context (not shown yet, or the driver lacks it)");
    if (request.width < 1 || request.height < 1)
        throw model::Error("cannot render an image of " + std::to_string(request.width) + "x" +
                           std::to_string(request.height) + " pixels");
    QImage image(request.width, request.height,
                 request.sixteenBits ? QImage::Format_RGBA64_Premultiplied
                                     : QImage::Format_RGBA8888_Premultiplied);
    if (image.isNull())
        throw model::Error("not enough memory for a " + std::to_string(request.width) + "x" +
                           std::to_string(request.height) + " image");

    makeGlCurrent();
    // As many samples as the widget's framebuffer, bound by makeGlCurrent(): the context's
    // format says 0 where Qt multisamples only the widget's framebuffer object. An offscreen
    // context has no such framebuffer: the samples the view asks for (defaultSurfaceFormat).
    const GLint samples = offscreenContext_ ? std::max(format().samples(), 0)
                                            : render::framebufferSamples(*gl_).count;
    const bool multisample = settings_.antiAliasing == AntiAliasing::Msaa;
    // FXAA reads pixels up to its reach away: each tile is drawn with that much of its
    // neighbours around it, so that the tiles join as the whole image would.
    const int margin =
        settings_.antiAliasing == AntiAliasing::Fxaa ? render::FxaaPass::kReachPixels : 0;
    int tileSide = std::min(render::OffscreenTarget::maxSide(*gl_), kMaxTileSide) - 2 * margin;
    if (request.maxTileSide > 0)
        tileSide = std::min(tileSide, request.maxTileSide);
    const std::vector<PixelRect> tiles = render::tileGrid(request.width, request.height, tileSide);
    std::vector<PixelRect> drawn;
    int targetWidth = 1, targetHeight = 1;
    for (const PixelRect& tile : tiles) {
        drawn.push_back(render::grownWithin(tile, margin, request.width, request.height));
        targetWidth = std::max(targetWidth, drawn.back().width);
        targetHeight = std::max(targetHeight, drawn.back().height);
    }
    Camera camera = camera_;
    camera.setViewport(request.width, request.height);
    const QColor clear = request.transparent ? QColor(Qt::transparent) : background_;
    const float lineWidth =
        kBoxLineWidth * static_cast<float>(devicePixelRatioF() * request.overlayScale);
    try {
        resetGlState();
        uploadChanges();
        // One target of the largest drawn tile's size serves every tile; without multisampling
        // the scene goes to a single-sample one first, which the FXAA pass (or a copy) reads.
        render::OffscreenTarget target(*gl_, targetWidth, targetHeight, multisample ? samples : 0,
                                       request.sixteenBits);
        std::optional<render::SingleSampleTarget> scene;
        if (!multisample)
            scene.emplace(*gl_, targetWidth, targetHeight, request.sixteenBits);
        for (std::size_t i = 0; i < tiles.size(); ++i) {
            const PixelRect& region = drawn[i];
            // A single tile is the whole image: the plain projection, no sub-frustum.
            camera.setTile(tiles.size() > 1 ? std::optional(region) : std::nullopt);
            if (scene)
                scene->bind(region.width, region.height);
            else
                target.bind(region.width, region.height);
            gl_->glClearColor(clear.redF(), clear.greenF(), clear.blueF(), clear.alphaF());
            gl_->glClearDepth(1.0);
            gl_->glDepthMask(GL_TRUE);
            gl_->glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
            drawScene(camera, lineWidth);
            if (scene) {
                target.bind(region.width, region.height);
                fxaa_->draw(scene->colour(), region.width, region.height,
                            settings_.antiAliasing == AntiAliasing::Fxaa);
            }
            target.readInto(image, tiles[i], region);
        }
    } catch (...) {
        gl_->glBindFramebuffer(GL_FRAMEBUFFER, hostFramebuffer());
        doneGlCurrent();
        throw;
    }
    gl_->glBindFramebuffer(GL_FRAMEBUFFER, hostFramebuffer());
    doneGlCurrent();

    if (settings_.showLegend && !legend_->isEmpty()) {
        // Laid out in the view's logical pixels, scaled up to the image's.
        const double scale = devicePixelRatioF() * request.overlayScale;
        image.setDotsPerMeterX(qRound(logicalDpiX() / 0.0254));
        image.setDotsPerMeterY(qRound(logicalDpiY() / 0.0254));
        QPainter painter(&image);
        painter.setFont(font());
        painter.scale(scale, scale);
        legend_->paint(painter,
                       QRect(0, 0, int(request.width / scale), int(request.height / scale)));
    }
    return image;
}

void ParticleView::uploadHalo() {
    const auto sphereOf = [this](std::size_t i) {
        return i < shownSpheres_.size() ? shownSpheres_[i] : glm::vec4(0.0f);
    };
    const std::optional<std::size_t> hoveredParticle = this->hoveredParticle();
    const std::optional<std::size_t> hoveredEllipsoid = hoveredClusterEllipsoid();
    std::vector<glm::vec4> selected;
    selected.reserve(selectedIndices_.size());
    for (const std::size_t i : selectedIndices_)
        if (i != hoveredParticle)
            selected.push_back(sphereOf(i));
    halo_->setSpheres(selected,
                      hoveredParticle ? std::optional(sphereOf(*hoveredParticle)) : std::nullopt);
    const std::vector<render::Ellipsoid>& ellipsoids = clusterGlyphs_.ellipsoids();
    std::vector<render::Ellipsoid> selectedEllipsoids;
    for (const std::size_t e : selectedClusterEllipsoids())
        if (e != hoveredEllipsoid)
            selectedEllipsoids.push_back(ellipsoids[e]);
    std::optional<render::Ellipsoid> hovered =
        hoveredEllipsoid ? std::optional(ellipsoids[*hoveredEllipsoid]) : std::nullopt;
    // Particles drawn as ellipsoids get their halo around the ellipsoid.
    const ParticleEllipsoids& shaped = particleEllipsoids_;
    const auto shapedAs = [&](std::size_t particle) -> const render::Ellipsoid* {
        const auto at =
            std::lower_bound(shaped.particles.begin(), shaped.particles.end(), particle);
        return at != shaped.particles.end() && *at == particle
                   ? &shaped.ellipsoids[std::size_t(at - shaped.particles.begin())]
                   : nullptr;
    };
    for (const std::size_t i : selectedIndices_)
        if (const render::Ellipsoid* e = shapedAs(i); e && i != hoveredParticle)
            selectedEllipsoids.push_back(*e);
    if (const render::Ellipsoid* e = hoveredParticle ? shapedAs(*hoveredParticle) : nullptr)
        hovered = *e;
    halo_->setEllipsoids(selectedEllipsoids, hovered);
}

} // namespace coalesce::views
