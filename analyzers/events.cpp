#include "analyzers/events.h"

namespace skillscope::analyzers {

const char* to_string(PassOutcome o) {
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

const char* to_string(ObservedSkill s) {
  switch (s) {
    case ObservedSkill::kKick: return "K";
    case ObservedSkill::kAlignNonDribbling: return "AnotD";
    case ObservedSkill::kDribblingRotate: return "DR";
    case ObservedSkill::kDribblingMove: return "DM";
    case ObservedSkill::kNone: return "none";
  }
  return "none";
}

const char* to_string(EpisodeEnd e) {
  switch (e) {
    case EpisodeEnd::kKicked: return "kicked";
    case EpisodeEnd::kLost: return "lost";
    case EpisodeEnd::kStopped: return "stopped";
  }
  return "stopped";
}

}  // namespace skillscope::analyzers
