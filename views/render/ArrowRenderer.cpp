#include "views/render/ArrowRenderer.h"

#include <cstddef>

namespace coalesce::views::render {
namespace {

constexpr InstanceAttribute kAttributes[] = {
    {0, 3, GL_FLOAT, false, offsetof(Arrow, base)},
    {1, 3, GL_FLOAT, false, offsetof(Arrow, tip)},
    {2, 3, GL_FLOAT, false, offsetof(Arrow, shaftRadius)}, // + headRadius, headLength
    {3, 4, GL_UNSIGNED_BYTE, true, offsetof(Arrow, rgba)},
};
static_assert(offsetof(Arrow, headRadius) == offsetof(Arrow, shaftRadius) + sizeof(float) &&
              offsetof(Arrow, headLength) == offsetof(Arrow, headRadius) + sizeof(float));

} // namespace

ArrowRenderer::ArrowRenderer(QOpenGLFunctions_4_5_Core& gl, SurfaceOutput output)
    : InstancedGlyphs(gl, QStringLiteral(":/shaders/arrow.vert"),
                      QStringLiteral(":/shaders/arrow.frag"), kAttributes, sizeof(Arrow), output) {}

} // namespace coalesce::views::render
