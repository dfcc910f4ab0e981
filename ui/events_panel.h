// The events panel: every event of the log in one sortable table, filtered by kind, team,
// robot, outcome, skill, half and time range and by a query over the rows' fields
// (replay::EventQuery). Clicking a row seeks there; the filtered list plays as a playlist.
#pragma once

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QTableView>
#include <QWidget>
#include <memory>
#include <vector>

#include "analyzers/replay/event_query.h"
#include "ui/event_table_model.h"

namespace skillscope::ui {

class EventsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit EventsPanel(QWidget* parent = nullptr);
  void set_rows(std::vector<replay::EventRow> rows);
  // The query box's text; false (and the error shown under it) when it does not parse.
  bool set_query(const QString& text);
  QString query_error() const { return error_->text(); }
  // The filter the controls describe (the query as last parsed).
  replay::EventFilter filter() const;
  // Applies the controls' filter now (they apply themselves as they change).
  void apply();

  QTableView* table() const { return table_; }
  EventTableModel* model() const { return model_; }
  int shown_count() const { return model_->rowCount(); }
  // The filtered rows' (start, end) spans, in the table's order.
  std::vector<std::pair<double, double>> shown_spans() const;
  // Selects the next / previous shown row after / before t and seeks to it.
  void step_result(double t, bool forward);
  void click_row(int row);

  QComboBox* kind_box() const { return kind_; }
  QComboBox* team_box() const { return team_; }
  QComboBox* half_box() const { return half_; }
  QDoubleSpinBox* lead_in() const { return lead_in_; }
  QDoubleSpinBox* lead_out() const { return lead_out_; }

 Q_SIGNALS:
  void seekRequested(double t);
  void playlistRequested(std::vector<std::pair<double, double>> spans, double lead_in,
                         double lead_out);

 private:
  QWidget* build_filters();
  // The filter controls and the query as the last run left them (QSettings "events/..."),
  // and saving them as they change.
  void restore_filters();
  void save_filters() const;
  std::shared_ptr<const std::vector<replay::EventRow>> rows_;
  EventTableModel* model_ = nullptr;
  QTableView* table_ = nullptr;
  QComboBox *kind_ = nullptr, *team_ = nullptr, *skill_ = nullptr, *half_ = nullptr,
            *outcome_ = nullptr;
  QSpinBox* robot_ = nullptr;
  QDoubleSpinBox *from_ = nullptr, *to_ = nullptr, *lead_in_ = nullptr, *lead_out_ = nullptr;
  QLineEdit* query_ = nullptr;
  QLabel* error_ = nullptr;
  QLabel* count_ = nullptr;
  replay::EventQuery parsed_;
  std::string parsed_text_;  // the query parsed_ was read from
};

}  // namespace skillscope::ui
