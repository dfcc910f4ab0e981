// The variant view's lanes and spans: config A's and config B's skill per carrier frame,
// and the spans where they chose differently (analyzers/compare's DivergentSpan), in
// seconds since the log's first record, for the timeline and the divergence table.
#pragma once

#include <optional>
#include <vector>

#include "analyzers/compare/divergence.h"
#include "analyzers/replay/lanes.h"

namespace skillscope::replay {

// One lane of skill spans from decisions in frame order, in seconds after `origin` (the
// log's first record, as the other lanes): a span per run of consecutive frames of one
// carrier with one skill.
Lane decision_lane(const std::vector<analyzers::VariantDecision>& rows, LaneKind kind,
                   Timestamp origin);

// The spans sorted by start time (compare_decisions gives them longest first), their
// t_start and t_end set to seconds after `origin` from their start and end times.
std::vector<analyzers::DivergentSpan> by_start(std::vector<analyzers::DivergentSpan> spans,
                                               Timestamp origin);

// A span per divergence (spans sorted by start), labelled "A>B" with both skills.
Lane divergence_lane(const std::vector<analyzers::DivergentSpan>& spans);

// "K", "AnotD", "DR", "DM" or "none" (that side had no decision).
const char* side_skill(const std::optional<analyzers::VariantDecision>& d);

// The start of the first span starting strictly after t (forward) or of the last one
// starting before t - 0.05 s (backward, so a repeated press moves on); spans by start.
std::optional<double> next_divergence(const std::vector<analyzers::DivergentSpan>& spans, double t,
                                      bool forward);

}  // namespace skillscope::replay
