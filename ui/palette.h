// The GUI's fixed colours: teams, skills (K, A-not-D, D_R, D_M), pass outcomes, lanes.
#pragma once

#include <QColor>

#include "analyzers/replay/lanes.h"
#include "core/world/world_frame.h"

namespace skillscope::ui {

QColor team_color(world::TeamColor c);
// One colour per lane category; the skills keep theirs everywhere (lanes, field, legend).
QColor category_color(replay::Category c);
QColor skill_color(skills::Skill s);
// The variant view's ghost of config B on the field (drawn dashed and translucent).
QColor variant_ghost_color();

inline const QColor kFieldGreen{38, 110, 62};
inline const QColor kLineWhite{235, 240, 235};
inline const QColor kPanelDark{32, 35, 40};

}  // namespace skillscope::ui
