// Markdown renderings of the simulator's Tables 2 and 3 (core/sim/tables.h computes them),
// in the paper's layout with the paper's figure beside each cell.
#pragma once

#include <string>

#include "core/sim/tables.h"

namespace skillscope::app {

std::string table_markdown(const sim::Table& t);
// The same table with every cell as "successes / steals / out of bounds / timeouts".
std::string table_causes_markdown(const sim::Table& t);

}  // namespace skillscope::app
