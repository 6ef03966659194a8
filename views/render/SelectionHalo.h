#pragma once
// Halos around the selected spheres, ellipsoids and arrows and the hovered ones (ARCHITECTURE.md
// §4: the
// selection is an outline in screen space, never a colour change). The glyphs are ray cast
// once more, unlit,
// into a coverage mask with the view's own depth buffer (attached, not copied), so only
// their visible parts count; a full-screen pass then paints the halo colour on the pixels
// within the halo width of the mask that the mask does not cover. The spheres' own pixels
// are never touched. Works with a multisampled view (the mask has the view's samples).
// Needs the current 4.5 core context in every call, including the destructor; GUI thread.

#include "views/render/ArrowRenderer.h"
#include "views/render/EllipsoidRenderer.h"
#include "views/render/FullScreenTriangle.h"
#include "views/render/SphereRenderer.h"

#include <QOpenGLFunctions_4_5_Core>
#include <glm/glm.hpp>
#include <memory>
#include <span>

class QOpenGLShaderProgram;

namespace coalesce::views {
class Camera;
}

namespace coalesce::views::render {

class SelectionHalo {
public:
    // Throws model::Error when the shaders do not build.
    explicit SelectionHalo(QOpenGLFunctions_4_5_Core& gl);
    ~SelectionHalo();
    SelectionHalo(const SelectionHalo&) = delete;
    SelectionHalo& operator=(const SelectionHalo&) = delete;

    // In SphereRenderer's coordinates (centre relative to the draw offset, w = radius). The
    // hovered spheres take the hover colour (views/HighlightColours.h); they need not be among
    // the selected.
    void setSpheres(std::span<const glm::vec4> selected, std::span<const glm::vec4> hovered);
    // In EllipsoidRenderer's coordinates; their colours are not used.
    void setEllipsoids(std::span<const Ellipsoid> selected, std::span<const Ellipsoid> hovered);
    // In ArrowRenderer's coordinates; their colours are not used.
    void setArrows(std::span<const Arrow> selected, std::span<const Arrow> hovered);
    bool isEmpty() const {
        return coverage_.count() == 0 && ellipsoidCoverage_.count() == 0 &&
               arrowCoverage_.count() == 0;
    }

    void setWidth(float pixels) { widthPixels_ = pixels; } // device pixels, at most 8

    // Outlines the glyphs as they show in `framebuffer` (bound, the camera's viewport; a
    // framebuffer object, not the window's): its depth buffer, drawn by the view's spheres,
    // decides which parts are visible. Leaves
    // `framebuffer` bound with depth test and depth writes on.
    void draw(const Camera& camera, const glm::dvec3& offset, GLuint framebuffer);

private:
    // Mask textures of the framebuffer's size and samples, with its depth attached.
    void prepareMask(GLuint framebuffer, int width, int height, int samples);
    void releaseMask();

    QOpenGLFunctions_4_5_Core& gl_;
    // Unlit: red marks the selected glyphs, green the hovered one.
    SphereRenderer coverage_;
    EllipsoidRenderer ellipsoidCoverage_;
    ArrowRenderer arrowCoverage_;
    std::unique_ptr<QOpenGLShaderProgram> outline_;
    GLint colourLocations_[3] = {};
    GLuint maskFramebuffer_ = 0;
    GLuint resolveFramebuffer_ = 0;
    GLuint mask_ = 0;     // the view's samples
    GLuint resolved_ = 0; // one sample per pixel, for the outline pass; mask_ when not multisampled
    FullScreenTriangle triangle_;
    int width_ = 0, height_ = 0, samples_ = -1;
    float widthPixels_ = 2.0f;
};

} // namespace coalesce::views::render
