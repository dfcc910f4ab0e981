// The report's pictures as inline SVG, drawn from the match report's model: every mark is
// an element with a class naming what it stands for (a pass arrow is `line.pass`, one per
// pass), so a test can count them in the page a browser loaded. Colours come from CSS
// variables of the page (html_page.cpp), so the light, dark and print styles recolour them.
#pragma once

#include <string>

#include "analyzers/html_report/match_report.h"

namespace skillscope::analyzers::html {

// Who held the ball over the match: a bar per second span, yellow / blue / nobody.
std::string possession_timeline_svg(const MatchReport& r);
// One team's passes on the field, an arrow from the kick to where the ball ended, coloured
// by outcome; a pass begun under a possession threat (eq. (2)) is dashed and ringed.
std::string pass_map_svg(const MatchReport& r, world::TeamColor team);
// Threats (at their start) and steals on the field: threats counted per square metre as a
// heat map, each steal a cross.
std::string heat_map_svg(const MatchReport& r);
// Table 1's uses by skill and team: the total as an outlined bar, the successes filled.
std::string table1_bars_svg(const MatchReport& r);
// E(pt) of each pass's target (eq. (1)-(3), the episode's hindsight target, evaluated at
// the episode's start) against the pass's outcome.
std::string ept_vs_outcome_svg(const MatchReport& r);

// The CSS class of a pass outcome's colour ("completed", "intercepted", "out", "goal",
// "missed", "other").
const char* outcome_class(world::PassOutcome o);

}  // namespace skillscope::analyzers::html
