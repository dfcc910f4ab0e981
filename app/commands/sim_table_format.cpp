#include "app/commands/sim_table_format.h"

#include <cstdio>
#include <sstream>

namespace skillscope::app {
namespace {

const char* approach_label(sim::Approach a) {
  switch (a) {
    case sim::Approach::kAlignNonDribbling: return "A¬D";
    case sim::Approach::kDribblingRotate: return "D_R";
    case sim::Approach::kDribblingMove: return "D_M";
    case sim::Approach::kSda: return "SDA";
    case sim::Approach::kKick: return "kick";
  }
  return "?";
}

void header(std::ostringstream& o, const sim::Table& t, const std::string& title) {
  o << "### " << title << "\n\n| Approach |";
  for (const auto& c : t.cells) {
    char b[64];
    std::snprintf(b, sizeof b, " %s d_T=%.0f mm |",
                  c.opponent == sim::TakerMode::kDriveToBall ? "Drive to ball" : "Clear ball",
                  c.d_t * 1000);
    o << b;
  }
  o << "\n|---|";
  for (std::size_t i = 0; i < t.cells.size(); ++i) o << "---|";
  o << "\n";
}

}  // namespace

std::string table_markdown(const sim::Table& t) {
  std::ostringstream o;
  header(o, t, t.title);
  for (const auto& r : t.rows) {
    o << "| " << approach_label(r.approach) << " |";
    for (std::size_t i = 0; i < r.successes.size(); ++i) {
      o << " " << r.successes[i];
      if (!r.paper.empty()) o << " (paper " << r.paper[i] << ")";
      o << " |";
    }
    o << "\n";
  }
  return o.str();
}

std::string table_causes_markdown(const sim::Table& t) {
  std::ostringstream o;
  header(o, t, t.title + ": successes / steals / out of bounds / timeouts");
  for (const auto& r : t.rows) {
    o << "| " << approach_label(r.approach) << " |";
    for (std::size_t i = 0; i < r.successes.size(); ++i) {
      o << " " << r.successes[i] << " / " << r.steals[i] << " / " << r.out_of_bounds[i] << " / "
        << r.timeouts[i] << " |";
    }
    o << "\n";
  }
  return o.str();
}

}  // namespace skillscope::app
