#pragma once
// QCustomPlot's header as this build can read it: it spells Qt's `signals` and `foreach`
// keywords, which the build switches off (QT_NO_KEYWORDS, for oneTBB's headers; see
// CMakeLists.txt). Include this instead of <qcustomplot.h>; GUI thread only, as QCustomPlot.

#define signals Q_SIGNALS
#define foreach Q_FOREACH
#include <qcustomplot.h>
#undef foreach
#undef signals
