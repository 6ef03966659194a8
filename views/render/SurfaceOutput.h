#pragma once
// What a ray-cast glyph program writes where it hits: the lit surface, or (for the selection
// halos' coverage masks, views/render/SelectionHalo.h) the glyph's colour unlit where it is
// the visible surface of the depth already in the framebuffer (depth test LEQUAL, no depth
// writes). The shaders' UNLIT_COVERAGE variant.

namespace coalesce::views::render {

enum class SurfaceOutput {
    Shaded,
    CoverageOfDrawn,
};

} // namespace coalesce::views::render
