#include "ui/palette.h"

namespace skillscope::ui {

QColor team_color(world::TeamColor c) {
  return c == world::TeamColor::kYellow ? QColor(242, 196, 0) : QColor(40, 110, 230);
}

QColor category_color(replay::Category c) {
  using replay::Category;
  switch (c) {
    case Category::kYellow: return team_color(world::TeamColor::kYellow);
    case Category::kBlue: return team_color(world::TeamColor::kBlue);
    case Category::kNobody: return QColor(110, 110, 110);
    case Category::kSkillKick: return QColor(230, 70, 60);     // K
    case Category::kSkillAlign: return QColor(80, 190, 120);   // A-not-D
    case Category::kSkillRotate: return QColor(160, 90, 220);  // D_R
    case Category::kSkillMove: return QColor(250, 150, 30);    // D_M
    case Category::kObservedNone: return QColor(140, 140, 140);
    case Category::kThreat: return QColor(220, 40, 90);
    case Category::kPassCompleted: return QColor(70, 200, 90);
    case Category::kPassIntercepted: return QColor(230, 50, 50);
    case Category::kPassOut: return QColor(240, 160, 40);
    case Category::kGoal: return QColor(255, 255, 255);
    case Category::kShotMissed: return QColor(200, 120, 200);
    case Category::kPassOther: return QColor(150, 150, 150);
    case Category::kKick: return QColor(190, 190, 190);
    case Category::kStageRunning: return QColor(60, 120, 170);
    case Category::kStageBreak: return QColor(90, 90, 100);
    case Category::kCommand: return QColor(230, 230, 230);
    case Category::kBallUnseen: return QColor(200, 80, 80);
    case Category::kCameraGap: return QColor(255, 60, 60);
    case Category::kDivergence: return QColor(240, 70, 200);
  }
  return Qt::gray;
}

QColor variant_ghost_color() { return QColor(90, 225, 255); }

QColor skill_color(skills::Skill s) { return category_color(replay::skill_category(s)); }

}  // namespace skillscope::ui
