#pragma once
// The 3D view's anti-aliasing modes are the model's (model/AntiAliasing.h, where sessions and
// the command line name them); the views and their renderers use them under their own names.

#include "model/AntiAliasing.h"

namespace coalesce::views {

using model::AntiAliasing;
using model::antiAliasingNamed;
using model::nameOf;

} // namespace coalesce::views
