// How a kick ended: the one list of pass outcomes, shared by the analyzers (what they
// conclude from a log) and the simulator's ground truth (what happened), with one spelling.
#pragma once

namespace skillscope::world {

// kOwnGoal: the ball went into the kicker's own goal (a goal for the other team).
enum class PassOutcome {
  kCompleted,
  kIntercepted,
  kOutTouchLine,
  kOutGoalLine,
  kGoal,
  kShotMissed,
  kOther,
  kOwnGoal
};

// "completed", "intercepted", "out_touch_line", "out_goal_line", "goal", "shot_missed",
// "other", "own_goal": the spelling of the SQLite store and the ground-truth JSON.
inline const char* to_string(PassOutcome o) {
  switch (o) {
    case PassOutcome::kCompleted: return "completed";
    case PassOutcome::kIntercepted: return "intercepted";
    case PassOutcome::kOutTouchLine: return "out_touch_line";
    case PassOutcome::kOutGoalLine: return "out_goal_line";
    case PassOutcome::kGoal: return "goal";
    case PassOutcome::kShotMissed: return "shot_missed";
    case PassOutcome::kOther: return "other";
    case PassOutcome::kOwnGoal: return "own_goal";
  }
  return "other";
}

}  // namespace skillscope::world
