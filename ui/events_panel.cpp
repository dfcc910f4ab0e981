#include "ui/events_panel.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

namespace skillscope::ui {
namespace {

QComboBox* combo(const QStringList& items, const QString& tip) {
  auto* c = new QComboBox;
  c->addItems(items);
  c->setToolTip(tip);
  return c;
}

QDoubleSpinBox* seconds_box(double max, const QString& special, const QString& tip) {
  auto* s = new QDoubleSpinBox;
  s->setRange(0, max);
  s->setDecimals(1);
  s->setSuffix(" s");
  s->setSpecialValueText(special);
  s->setToolTip(tip);
  return s;
}

std::optional<std::string> chosen(const QComboBox* c) {
  if (c->currentIndex() <= 0) return std::nullopt;
  return c->currentText().toStdString();
}

}  // namespace

EventsPanel::EventsPanel(QWidget* parent) : QWidget(parent) {
  model_ = new EventTableModel(this);
  table_ = new QTableView;
  table_->setModel(model_);
  table_->setSortingEnabled(true);
  table_->sortByColumn(0, Qt::AscendingOrder);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->verticalHeader()->setVisible(false);
  table_->verticalHeader()->setDefaultSectionSize(20);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setToolTip(tr("Click a row to go there; click a header to sort"));
  connect(table_, &QTableView::clicked, this, [this](const QModelIndex& i) { click_row(i.row()); });

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(build_filters());
  layout->addWidget(table_, 1);
}

QWidget* EventsPanel::build_filters() {
  QStringList kinds = {tr("any kind")};
  for (int k = 0; k < replay::kRowKindCount; ++k)
    kinds << replay::row_kind_name(static_cast<replay::RowKind>(k));
  kind_ = combo(kinds, tr("Only events of this kind"));
  team_ = combo({tr("any team"), "yellow", "blue"}, tr("Only events of this team"));
  skill_ = combo({tr("any skill"), "K", "AnotD", "DR", "DM", "none"},
                 tr("Only events of this observed skill"));
  half_ = combo({tr("any half"), "first", "second", "extra_first", "extra_second", "shootout"},
                tr("Only events in this half (from the referee's stages)"));
  outcome_ =
      combo({tr("any outcome"), "completed", "intercepted", "out_touch_line", "out_goal_line",
             "goal", "own_goal", "shot_missed", "other", "kicked", "lost", "stopped"},
            tr("Only passes of this outcome, episodes that ended so"));
  robot_ = new QSpinBox;
  robot_->setRange(-1, 15);
  robot_->setValue(-1);
  robot_->setSpecialValueText(tr("any robot"));
  robot_->setToolTip(tr("Only events of this robot id"));
  from_ = seconds_box(1e6, tr("start"), tr("Only events at or after this time"));
  to_ = seconds_box(1e6, tr("end"), tr("Only events at or before this time"));
  query_ = new QLineEdit;
  query_->setPlaceholderText(
      tr("query, e.g. kind = pass and outcome = intercepted and threat_at_start"));
  QString fields;
  for (const auto& f : replay::query_fields())
    fields += (fields.isEmpty() ? "" : ", ") + QString::fromStdString(f);
  query_->setToolTip(
      tr("Fields: %1. Operators = != < <= > >=, and, or, not, parentheses; a yes/no field alone "
         "means it holds.")
          .arg(fields));
  error_ = new QLabel;
  error_->setStyleSheet("color: #e05050");
  count_ = new QLabel;
  QSettings settings;
  lead_in_ = seconds_box(60, "", tr("Seconds played before each event of the playlist"));
  lead_in_->setValue(settings.value("playlist/lead_in", 3.0).toDouble());
  lead_out_ = seconds_box(60, "", tr("Seconds played after each event of the playlist"));
  lead_out_->setValue(settings.value("playlist/lead_out", 1.0).toDouble());
  auto* play = new QPushButton(tr("Play list"));
  play->setToolTip(
      tr("Play the filtered events one after the other, each with its lead-in and lead-out"));
  connect(play, &QPushButton::clicked, this, [this] {
    Q_EMIT playlistRequested(shown_spans(), lead_in_->value(), lead_out_->value());
  });

  restore_filters();
  for (QComboBox* c : {kind_, team_, skill_, half_, outcome_}) {
    connect(c, &QComboBox::currentIndexChanged, this, &EventsPanel::apply);
    connect(c, &QComboBox::currentIndexChanged, this, &EventsPanel::save_filters);
  }
  connect(robot_, &QSpinBox::valueChanged, this, &EventsPanel::apply);
  connect(from_, &QDoubleSpinBox::valueChanged, this, &EventsPanel::apply);
  connect(to_, &QDoubleSpinBox::valueChanged, this, &EventsPanel::apply);
  connect(robot_, &QSpinBox::valueChanged, this, &EventsPanel::save_filters);
  connect(from_, &QDoubleSpinBox::valueChanged, this, &EventsPanel::save_filters);
  connect(to_, &QDoubleSpinBox::valueChanged, this, &EventsPanel::save_filters);
  connect(query_, &QLineEdit::returnPressed, this, [this] { set_query(query_->text()); });
  connect(lead_in_, &QDoubleSpinBox::valueChanged, this,
          [](double v) { QSettings().setValue("playlist/lead_in", v); });
  connect(lead_out_, &QDoubleSpinBox::valueChanged, this,
          [](double v) { QSettings().setValue("playlist/lead_out", v); });

  auto* box = new QWidget;
  auto* v = new QVBoxLayout(box);
  v->setContentsMargins(0, 0, 0, 0);
  auto* row1 = new QHBoxLayout;
  for (QWidget* w :
       std::initializer_list<QWidget*>{kind_, team_, robot_, outcome_, skill_, half_, from_, to_}) {
    row1->addWidget(w);
  }
  row1->addStretch(1);
  auto* row2 = new QHBoxLayout;
  row2->addWidget(query_, 1);
  row2->addWidget(count_);
  row2->addWidget(new QLabel(tr("lead-in")));
  row2->addWidget(lead_in_);
  row2->addWidget(new QLabel(tr("lead-out")));
  row2->addWidget(lead_out_);
  row2->addWidget(play);
  v->addLayout(row1);
  v->addLayout(row2);
  v->addWidget(error_);
  error_->setVisible(false);
  return box;
}

namespace {

// Settings keys of the filter boxes; a box stores its item's text (not its index, so that
// an item added later does not shift what was chosen).
const char* const kComboKeys[] = {"events/kind", "events/team", "events/skill", "events/half",
                                  "events/outcome"};

}  // namespace

void EventsPanel::restore_filters() {
  QSettings s;
  QComboBox* boxes[] = {kind_, team_, skill_, half_, outcome_};
  for (std::size_t i = 0; i < std::size(boxes); ++i) {
    const int at = boxes[i]->findText(s.value(kComboKeys[i]).toString());
    boxes[i]->setCurrentIndex(at > 0 ? at : 0);
  }
  robot_->setValue(s.value("events/robot", -1).toInt());
  from_->setValue(s.value("events/from", 0.0).toDouble());
  to_->setValue(s.value("events/to", 0.0).toDouble());
  // A stored query that no longer parses stays in the box with its error, unapplied.
  if (const QString q = s.value("events/query").toString(); !q.isEmpty()) set_query(q);
}

void EventsPanel::save_filters() const {
  QSettings s;
  const QComboBox* boxes[] = {kind_, team_, skill_, half_, outcome_};
  for (std::size_t i = 0; i < std::size(boxes); ++i)
    s.setValue(kComboKeys[i], boxes[i]->currentIndex() > 0 ? boxes[i]->currentText() : QString());
  s.setValue("events/robot", robot_->value());
  s.setValue("events/from", from_->value());
  s.setValue("events/to", to_->value());
  s.setValue("events/query", QString::fromStdString(parsed_text_));
}

void EventsPanel::set_rows(std::vector<replay::EventRow> rows) {
  rows_ = std::make_shared<const std::vector<replay::EventRow>>(std::move(rows));
  apply();
}

bool EventsPanel::set_query(const QString& text) {
  if (query_->text() != text) query_->setText(text);
  auto q = replay::EventQuery::parse(text.toStdString());
  if (!q) {
    error_->setText(QString::fromStdString(q.error().to_string()));
    error_->setVisible(true);
    return false;
  }
  error_->clear();
  error_->setVisible(false);
  parsed_ = *q;
  parsed_text_ = text.toStdString();
  apply();
  save_filters();
  return true;
}

replay::EventFilter EventsPanel::filter() const {
  replay::EventFilter f;
  if (kind_->currentIndex() > 0)
    f.kinds = {static_cast<replay::RowKind>(kind_->currentIndex() - 1)};
  if (team_->currentIndex() > 0) {
    f.team = team_->currentIndex() == 1 ? world::TeamColor::kYellow : world::TeamColor::kBlue;
  }
  if (robot_->value() >= 0) f.robot = robot_->value();
  f.outcome = chosen(outcome_);
  f.skill = chosen(skill_);
  f.half = chosen(half_);
  if (from_->value() > 0) f.from = from_->value();
  if (to_->value() > 0) f.to = to_->value();
  f.query = parsed_;
  return f;
}

void EventsPanel::apply() {
  if (!rows_) return;
  model_->set_rows(rows_, replay::filter_rows(*rows_, filter()));
  const auto* header = table_->horizontalHeader();
  if (header->sortIndicatorSection() > 0 || header->sortIndicatorOrder() != Qt::AscendingOrder) {
    model_->sort(header->sortIndicatorSection(), header->sortIndicatorOrder());
  }
  count_->setText(tr("%1 of %2").arg(model_->rowCount()).arg(rows_->size()));
}

std::vector<std::pair<double, double>> EventsPanel::shown_spans() const {
  std::vector<std::pair<double, double>> out;
  for (int r = 0; r < model_->rowCount(); ++r)
    out.emplace_back(model_->row_at(r)->t, model_->row_at(r)->t_end);
  return out;
}

void EventsPanel::click_row(int row) {
  const replay::EventRow* r = model_->row_at(row);
  if (!r) return;
  table_->selectRow(row);
  Q_EMIT seekRequested(r->t);
}

void EventsPanel::step_result(double t, bool forward) {
  constexpr double kEps = 1e-6;
  std::optional<int> best;
  for (int r = 0; r < model_->rowCount(); ++r) {
    const double rt = model_->row_at(r)->t;
    if (forward && rt > t + kEps && (!best || rt < model_->row_at(*best)->t)) best = r;
    if (!forward && rt < t - kEps && (!best || rt > model_->row_at(*best)->t)) best = r;
  }
  if (best) click_row(*best);
}

}  // namespace skillscope::ui
