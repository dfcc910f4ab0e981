#include "ui/event_table_model.h"

#include <QColor>

#include "analyzers/table1.h"
#include "ui/palette.h"

namespace skillscope::ui {
namespace {

struct Column {
  const char* title;
  replay::RowColumn sort;
};
constexpr Column kColumns[] = {
    {"t (s)", replay::RowColumn::kTime},
    {"kind", replay::RowColumn::kKind},
    {"team", replay::RowColumn::kTeam},
    {"robot", replay::RowColumn::kRobot},
    {"outcome", replay::RowColumn::kOutcome},
    {"skill", replay::RowColumn::kSkill},
    {"conf", replay::RowColumn::kSkillConfidence},
    {"SDA", replay::RowColumn::kSdaSkill},
    {"threat", replay::RowColumn::kThreat},
    {"E", replay::RowColumn::kE},
    {"half", replay::RowColumn::kHalf},
    {"dur (s)", replay::RowColumn::kDuration},
    {"detail", replay::RowColumn::kTime},
};
constexpr int kColumnCount = static_cast<int>(std::size(kColumns));

QVariant cell(const replay::EventRow& r, int c) {
  switch (c) {
    case 0: return QString::number(r.t, 'f', 2);
    case 1: return QString(replay::row_kind_name(r.kind));
    case 2: return r.team ? QString(team_name(*r.team)) : QString();
    case 3: return r.robot < 0 ? QVariant() : QVariant(r.robot);
    case 4: return QString::fromStdString(r.outcome);
    case 5: return QString::fromStdString(r.skill);
    case 6: return r.skill_confidence ? QString::number(*r.skill_confidence, 'f', 2) : QString();
    case 7: return QString::fromStdString(r.sda_skill);
    case 8: return r.threat_at_start ? QString(*r.threat_at_start ? "yes" : "no") : QString();
    case 9: return r.e ? QString::number(*r.e, 'f', 2) : QString();
    case 10: return QString::fromStdString(r.half);
    case 11: return r.t_end > r.t ? QString::number(r.t_end - r.t, 'f', 2) : QString();
    case 12: return QString::fromStdString(r.detail);
  }
  return {};
}

}  // namespace

void EventTableModel::set_rows(std::shared_ptr<const std::vector<replay::EventRow>> rows,
                               std::vector<std::size_t> shown) {
  beginResetModel();
  rows_ = std::move(rows);
  shown_ = std::move(shown);
  endResetModel();
}

const replay::EventRow* EventTableModel::row_at(int r) const {
  if (!rows_ || r < 0 || r >= static_cast<int>(shown_.size())) return nullptr;
  return &(*rows_)[shown_[static_cast<std::size_t>(r)]];
}

int EventTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(shown_.size());
}

int EventTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumnCount;
}

QVariant EventTableModel::data(const QModelIndex& index, int role) const {
  const replay::EventRow* r = row_at(index.row());
  if (!r) return {};
  if (role == Qt::DisplayRole) return cell(*r, index.column());
  if (role == Qt::ToolTipRole) return QString::fromStdString(r->detail);
  // A label the model was unsure of (analyzers::kLowConfidence) is greyed out, with the
  // skill it is the confidence of.
  if (role == Qt::ForegroundRole && (index.column() == 5 || index.column() == 6) &&
      r->skill_confidence && *r->skill_confidence < analyzers::kLowConfidence)
    return QColor(Qt::gray);
  if (role == Qt::ForegroundRole && index.column() == 2 && r->team) {
    return category_color(*r->team == world::TeamColor::kYellow ? replay::Category::kYellow
                                                                : replay::Category::kBlue);
  }
  return {};
}

QVariant EventTableModel::headerData(int section, Qt::Orientation o, int role) const {
  if (o != Qt::Horizontal || role != Qt::DisplayRole || section < 0 || section >= kColumnCount)
    return {};
  return QString(kColumns[section].title);
}

void EventTableModel::sort(int column, Qt::SortOrder order) {
  if (!rows_ || column < 0 || column >= kColumnCount) return;
  beginResetModel();
  replay::sort_rows(*rows_, shown_, kColumns[column].sort, order == Qt::AscendingOrder);
  endResetModel();
}

}  // namespace skillscope::ui
