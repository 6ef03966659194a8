#pragma once
// The colours the views mark the selection and the hover brush with (ARCHITECTURE.md §2): the
// 3D halos and the Clusters table's rows use the same ones. Constants, GUI thread.

#include <QColor>

namespace coalesce::views {

// Light, so halos stand out against the dark background and on every type colour.
inline const QColor kSelectionHaloColour{250, 250, 250};
// What the mouse rests on, in any view.
inline const QColor kHoverColour{70, 190, 255};
// Table rows shaded by the share of a selection made elsewhere (another run, particles) that
// they hold: this colour, more opaque the larger the share.
inline const QColor kOverlapColour{255, 150, 0};

} // namespace coalesce::views
