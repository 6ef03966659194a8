#include "views/render/SelectionHalo.h"

#include "views/Camera.h"
#include "views/HighlightColours.h"
#include "views/render/InstancedGlyphs.h"
#include "views/render/ShaderProgram.h"

#include <QOpenGLShaderProgram>
#include <algorithm>
#include <utility>
#include <vector>

namespace coalesce::views::render {
namespace {

constexpr GLuint kMaskUnit = 0;         // halo.frag's binding
constexpr float kMaxWidthPixels = 8.0f; // halo.frag's kMaxWidth

// The mask colours halo.frag reads.
const std::uint32_t kSelectedMask = packRgba8({1.0f, 0.0f, 0.0f});
const std::uint32_t kHoveredMask = packRgba8({0.0f, 1.0f, 0.0f});

} // namespace

SelectionHalo::SelectionHalo(QOpenGLFunctions_4_5_Core& gl)
    : gl_(gl), coverage_(gl, SurfaceOutput::CoverageOfDrawn),
      ellipsoidCoverage_(gl, SurfaceOutput::CoverageOfDrawn),
      arrowCoverage_(gl, SurfaceOutput::CoverageOfDrawn), triangle_(gl) {
    outline_ = buildShaderProgram(QStringLiteral(":/shaders/upscale.vert"),
                                  QStringLiteral(":/shaders/halo.frag"));
    const GLuint id = outline_->programId();
    colourLocations_[0] = gl_.glGetUniformLocation(id, "selectedColour");
    colourLocations_[1] = gl_.glGetUniformLocation(id, "hoveredColour");
    colourLocations_[2] = gl_.glGetUniformLocation(id, "widthPixels");
    gl_.glCreateFramebuffers(1, &maskFramebuffer_);
    gl_.glCreateFramebuffers(1, &resolveFramebuffer_);
}

SelectionHalo::~SelectionHalo() {
    releaseMask();
    const GLuint framebuffers[2] = {maskFramebuffer_, resolveFramebuffer_};
    gl_.glDeleteFramebuffers(2, framebuffers);
}

void SelectionHalo::setSpheres(std::span<const glm::vec4> selected,
                               std::span<const glm::vec4> hovered) {
    std::vector<glm::vec4> spheres(selected.begin(), selected.end());
    spheres.insert(spheres.end(), hovered.begin(), hovered.end());
    std::vector<std::uint32_t> masks(spheres.size(), kHoveredMask);
    std::fill_n(masks.begin(), selected.size(), kSelectedMask);
    coverage_.setSpheres(spheres);
    coverage_.setColours(masks);
}

namespace {

// The selected glyphs with the selected mask colour, then the hovered ones with the hovered
// colour.
template <class Glyph>
std::vector<Glyph> masked(std::span<const Glyph> selected, std::span<const Glyph> hovered) {
    std::vector<Glyph> glyphs(selected.begin(), selected.end());
    glyphs.insert(glyphs.end(), hovered.begin(), hovered.end());
    for (std::size_t g = 0; g < glyphs.size(); ++g)
        glyphs[g].rgba = g < selected.size() ? kSelectedMask : kHoveredMask;
    return glyphs;
}

} // namespace

void SelectionHalo::setEllipsoids(std::span<const Ellipsoid> selected,
                                  std::span<const Ellipsoid> hovered) {
    ellipsoidCoverage_.setEllipsoids(masked(selected, hovered));
}

void SelectionHalo::setArrows(std::span<const Arrow> selected, std::span<const Arrow> hovered) {
    arrowCoverage_.setArrows(masked(selected, hovered));
}

void SelectionHalo::releaseMask() {
    const GLuint textures[2] = {mask_, resolved_ != mask_ ? resolved_ : 0};
    gl_.glDeleteTextures(2, textures);
    mask_ = resolved_ = 0;
}

void SelectionHalo::prepareMask(GLuint framebuffer, int width, int height, int samples) {
    if (width != width_ || height != height_ || samples != samples_) {
        releaseMask();
        width_ = width;
        height_ = height;
        samples_ = samples;
        const auto singleSample = [&] {
            GLuint texture = 0;
            gl_.glCreateTextures(GL_TEXTURE_2D, 1, &texture);
            gl_.glTextureStorage2D(texture, 1, GL_RG8, width, height);
            gl_.glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            gl_.glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            return texture;
        };
        if (samples > 1) {
            // Fixed sample locations, as the view's renderbuffers have: else incomplete.
            gl_.glCreateTextures(GL_TEXTURE_2D_MULTISAMPLE, 1, &mask_);
            gl_.glTextureStorage2DMultisample(mask_, samples, GL_RG8, width, height, GL_TRUE);
            resolved_ = singleSample();
            gl_.glNamedFramebufferTexture(resolveFramebuffer_, GL_COLOR_ATTACHMENT0, resolved_, 0);
        } else {
            mask_ = resolved_ = singleSample();
        }
        gl_.glNamedFramebufferTexture(maskFramebuffer_, GL_COLOR_ATTACHMENT0, mask_, 0);
    }
    // The view's depth buffer itself, attached anew each time: the view may have
    // reallocated it (resize), and a copy would cost a multisampled blit per frame.
    GLint type = GL_NONE, name = 0;
    gl_.glGetNamedFramebufferAttachmentParameteriv(framebuffer, GL_DEPTH_ATTACHMENT,
                                                   GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    if (type != GL_NONE)
        gl_.glGetNamedFramebufferAttachmentParameteriv(
            framebuffer, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &name);
    if (type == GL_RENDERBUFFER)
        gl_.glNamedFramebufferRenderbuffer(maskFramebuffer_, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                           GLuint(name));
    else if (type == GL_TEXTURE)
        gl_.glNamedFramebufferTexture(maskFramebuffer_, GL_DEPTH_ATTACHMENT, GLuint(name), 0);
    else
        gl_.glNamedFramebufferRenderbuffer(maskFramebuffer_, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                           0);
}

void SelectionHalo::draw(const Camera& camera, const glm::dvec3& offset, GLuint framebuffer) {
    // The window's own framebuffer (0) has no depth attachment to share: halos need an FBO,
    // as QOpenGLWidget and the offscreen renderers draw into.
    if (isEmpty() || framebuffer == 0)
        return;
    const int width = camera.viewportWidth(), height = camera.viewportHeight();
    prepareMask(framebuffer, width, height, framebufferSamples(gl_).count);

    // 1. Coverage of the glyphs' visible parts, with the view's samples and depth.
    gl_.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, maskFramebuffer_);
    const GLfloat empty[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    gl_.glClearNamedFramebufferfv(maskFramebuffer_, GL_COLOR, 0, empty);
    coverage_.draw(camera, offset);
    ellipsoidCoverage_.draw(camera, offset);
    arrowCoverage_.draw(camera, offset);
    // A pixel counts as covered when any of its samples is: the resolve averages them.
    if (resolved_ != mask_)
        gl_.glBlitNamedFramebuffer(maskFramebuffer_, resolveFramebuffer_, 0, 0, width, height, 0, 0,
                                   width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);

    // 2. The halo beside the coverage, over every sample of those pixels.
    gl_.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    gl_.glDisable(GL_DEPTH_TEST);
    gl_.glDepthMask(GL_FALSE);
    const GLuint id = outline_->programId();
    gl_.glUseProgram(id);
    for (const auto& [location, colour] : {std::pair{colourLocations_[0], kSelectionHaloColour},
                                           std::pair{colourLocations_[1], kHoverColour}})
        gl_.glProgramUniform3f(id, location, float(colour.redF()), float(colour.greenF()),
                               float(colour.blueF()));
    gl_.glProgramUniform1f(id, colourLocations_[2],
                           std::clamp(widthPixels_, 0.0f, kMaxWidthPixels));
    gl_.glBindTextureUnit(kMaskUnit, resolved_);
    triangle_.draw();
    gl_.glBindTextureUnit(kMaskUnit, 0);
    gl_.glUseProgram(0);
    gl_.glEnable(GL_DEPTH_TEST);
    gl_.glDepthFunc(GL_LESS);
    gl_.glDepthMask(GL_TRUE);
}

} // namespace coalesce::views::render
