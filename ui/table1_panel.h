// The Table 1 panel: the paper's Table 1, the SDA agreement and the match figures of the
// loaded run per team, as `skillscope stats` computes them, over the whole log, a half,
// running play only or a time range. Clicking a count lists the episodes behind it.
#pragma once

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QListWidget>
#include <QTableWidget>
#include <QWidget>
#include <optional>

#include "analyzers/replay/range_stats.h"

namespace skillscope::ui {

class Table1Panel : public QWidget {
  Q_OBJECT

 public:
  enum class RangeChoice { kWhole, kFirstHalf, kSecondHalf, kRunning, kBetween };
  explicit Table1Panel(QWidget* parent = nullptr);
  // The analysis and lanes the table counts from; both must outlive the next call.
  void set_input(std::shared_ptr<const analyzers::AnalysisResult> result,
                 std::shared_ptr<const replay::Lanes> lanes, Timestamp origin, std::string yellow,
                 std::string blue);
  void set_range(RangeChoice choice, double from = 0, double to = 0);
  std::optional<replay::TimeRange> range() const;
  void recompute();

  QTableWidget* table() const { return table_; }
  QTableWidget* figures() const { return figures_; }
  QListWidget* episodes() const { return episodes_; }
  // Lists the episodes behind a count cell (row: team x skill, column: a Table 1 column).
  void click_cell(int row, int column);
  // The start times of the listed episodes.
  std::vector<double> listed_times() const;
  // The table's row and column of a team's skill count.
  static int row_of(world::TeamColor team, int skill_index) {
    return (team == world::TeamColor::kBlue ? 4 : 0) + skill_index;
  }
  static int column_of(analyzers::Table1Column c) { return 2 + static_cast<int>(c); }

 Q_SIGNALS:
  void seekRequested(double t);
  void playlistRequested(std::vector<std::pair<double, double>> spans, double lead_in,
                         double lead_out);

 private:
  replay::RangeStatsInput input() const;
  void fill_figures(const std::vector<analyzers::TeamStats>& teams);
  std::shared_ptr<const analyzers::AnalysisResult> result_;
  std::shared_ptr<const replay::Lanes> lanes_;
  Timestamp origin_;
  std::string yellow_, blue_;
  QComboBox* range_box_ = nullptr;
  QDoubleSpinBox *from_ = nullptr, *to_ = nullptr;
  QTableWidget* table_ = nullptr;
  QTableWidget* figures_ = nullptr;
  QListWidget* episodes_ = nullptr;
  std::vector<std::pair<double, double>> listed_;
};

}  // namespace skillscope::ui
