#include "ui/table1_panel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

namespace skillscope::ui {
namespace {

// As `skillscope stats` heads a team: "Sim Yellow (yellow)", or the colour alone.
QString team_label(const analyzers::TeamStats& t) {
  if (t.name.empty() || t.name == t.color) return QString::fromStdString(t.color);
  return QString::fromStdString(t.name + " (" + t.color + ")");
}

constexpr const char* kSkills[] = {"K", "AnotD", "DR", "DM"};

QTableWidgetItem* item(const QString& text, bool clickable = false) {
  auto* i = new QTableWidgetItem(text);
  i->setFlags(clickable ? Qt::ItemIsEnabled | Qt::ItemIsSelectable : Qt::ItemIsEnabled);
  if (clickable) i->setToolTip(QObject::tr("Click to list the episodes behind this count"));
  return i;
}

QString pct(int a, int b) {
  return b > 0 ? QString(" (%1%)").arg(100.0 * a / b, 0, 'f', 0) : QString();
}

}  // namespace

Table1Panel::Table1Panel(QWidget* parent) : QWidget(parent) {
  range_box_ = new QComboBox;
  range_box_->addItems({tr("whole log"), tr("first half"), tr("second half"),
                        tr("running play only"), tr("between")});
  range_box_->setToolTip(tr("Count only the episodes and events that start inside this range"));
  from_ = new QDoubleSpinBox;
  to_ = new QDoubleSpinBox;
  for (QDoubleSpinBox* s : {from_, to_}) {
    s->setRange(0, 1e6);
    s->setDecimals(1);
    s->setSuffix(" s");
  }
  auto* apply = new QPushButton(tr("Recompute"));
  connect(range_box_, &QComboBox::currentIndexChanged, this, &Table1Panel::recompute);
  connect(apply, &QPushButton::clicked, this, &Table1Panel::recompute);

  table_ = new QTableWidget(8, 2 + analyzers::kTable1Columns);
  table_->setHorizontalHeaderLabels({tr("team"), tr("skill"), tr("kicked"), tr("uses"),
                                     tr("threat pass ok"), tr("threat passes"),
                                     tr("threat unknown")});
  table_->verticalHeader()->setVisible(false);
  table_->verticalHeader()->setDefaultSectionSize(20);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  connect(table_, &QTableWidget::cellClicked, this, &Table1Panel::click_cell);

  figures_ = new QTableWidget(2, 10);
  figures_->setHorizontalHeaderLabels({tr("team"), tr("possession s"), tr("running s"),
                                       tr("passes"), tr("completed"), tr("interceptions"),
                                       tr("steals"), tr("shots"), tr("goals"), tr("SDA agrees")});
  figures_->verticalHeader()->setVisible(false);
  figures_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  figures_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  figures_->setMaximumHeight(80);

  episodes_ = new QListWidget;
  episodes_->setToolTip(tr("Click an episode to go to its start"));
  connect(episodes_, &QListWidget::itemClicked, this, [this](QListWidgetItem* i) {
    Q_EMIT seekRequested(listed_[static_cast<std::size_t>(episodes_->row(i))].first);
  });
  auto* play = new QPushButton(tr("Play these"));
  play->setToolTip(tr("Play the listed episodes as a playlist"));
  connect(play, &QPushButton::clicked, this, [this] {
    QSettings s;
    Q_EMIT playlistRequested(listed_, s.value("playlist/lead_in", 3.0).toDouble(),
                             s.value("playlist/lead_out", 1.0).toDouble());
  });

  auto* top = new QHBoxLayout;
  top->addWidget(range_box_);
  top->addWidget(from_);
  top->addWidget(new QLabel(tr("to")));
  top->addWidget(to_);
  top->addWidget(apply);
  top->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(top);
  layout->addWidget(table_, 2);
  layout->addWidget(figures_);
  auto* bottom = new QHBoxLayout;
  bottom->addWidget(new QLabel(tr("Episodes behind the cell")));
  bottom->addStretch(1);
  bottom->addWidget(play);
  layout->addLayout(bottom);
  layout->addWidget(episodes_, 1);
}

void Table1Panel::set_input(std::shared_ptr<const analyzers::AnalysisResult> result,
                            std::shared_ptr<const replay::Lanes> lanes, Timestamp origin,
                            std::string yellow, std::string blue) {
  result_ = std::move(result);
  lanes_ = std::move(lanes);
  origin_ = origin;
  yellow_ = std::move(yellow);
  blue_ = std::move(blue);
  recompute();
}

void Table1Panel::set_range(RangeChoice choice, double from, double to) {
  from_->setValue(from);
  to_->setValue(to);
  const QSignalBlocker block(range_box_);
  range_box_->setCurrentIndex(static_cast<int>(choice));
  recompute();
}

std::optional<replay::TimeRange> Table1Panel::range() const {
  if (!lanes_) return std::nullopt;
  switch (static_cast<RangeChoice>(range_box_->currentIndex())) {
    case RangeChoice::kWhole: return std::nullopt;
    case RangeChoice::kFirstHalf:
      return replay::half_range(*lanes_, world::Stage::kNormalFirstHalf);
    case RangeChoice::kSecondHalf:
      return replay::half_range(*lanes_, world::Stage::kNormalSecondHalf);
    case RangeChoice::kRunning: return replay::running_play(*lanes_);
    case RangeChoice::kBetween: return replay::between(from_->value(), to_->value());
  }
  return std::nullopt;
}

replay::RangeStatsInput Table1Panel::input() const {
  return replay::RangeStatsInput{result_.get(), lanes_.get(), origin_, yellow_, blue_};
}

void Table1Panel::recompute() {
  episodes_->clear();
  listed_.clear();
  if (!result_ || !lanes_) return;
  const auto teams = replay::range_stats(input(), range());
  for (std::size_t t = 0; t < teams.size(); ++t) {
    const auto& team = teams[t];
    for (int s = 0; s < 4; ++s) {
      const int row = static_cast<int>(t) * 4 + s;
      const auto& c = team.skills[static_cast<std::size_t>(s)];
      table_->setItem(row, 0, item(team_label(team)));
      table_->setItem(row, 1, item(kSkills[s]));
      table_->setItem(
          row, 2, item(QString::number(c.uses_success) + pct(c.uses_success, c.uses_total), true));
      table_->setItem(row, 3, item(QString::number(c.uses_total), true));
      table_->setItem(row, 4,
                      item(QString::number(c.threat_pass_success) +
                               pct(c.threat_pass_success, c.threat_pass_total),
                           true));
      table_->setItem(row, 5, item(QString::number(c.threat_pass_total), true));
      table_->setItem(row, 6, item(QString::number(c.threat_unknown), true));
    }
  }
  fill_figures(teams);
}

void Table1Panel::fill_figures(const std::vector<analyzers::TeamStats>& teams) {
  for (std::size_t t = 0; t < teams.size(); ++t) {
    const auto& f = teams[t].figures;
    const int r = static_cast<int>(t);
    figures_->setItem(r, 0, item(team_label(teams[t])));
    figures_->setItem(r, 1, item(QString::number(f.possession_s, 'f', 1)));
    figures_->setItem(r, 2, item(QString::number(f.running_s, 'f', 1)));
    const int counts[] = {f.passes, f.passes_completed, f.interceptions, f.steals, f.shots,
                          f.goals};
    for (int k = 0; k < 6; ++k) figures_->setItem(r, 3 + k, item(QString::number(counts[k])));
    const auto& a = teams[t].agreement;
    figures_->setItem(
        r, 9,
        item(a ? QString("%1 of %2").arg(a->agree_total).arg(a->agree_total + a->differ_total)
               : QString("-")));
  }
}

void Table1Panel::click_cell(int row, int column) {
  if (!result_ || row < 0 || row >= 8 || column < 2 || column >= 2 + analyzers::kTable1Columns)
    return;
  const auto team = row < 4 ? world::TeamColor::kYellow : world::TeamColor::kBlue;
  const auto col = static_cast<analyzers::Table1Column>(column - 2);
  const auto eps = replay::cell_episodes(input(), range(), team, kSkills[row % 4], col);
  episodes_->clear();
  listed_.clear();
  for (std::size_t i : eps) {
    const auto& e = result_->episodes[i];
    const double t0 = (e.start - origin_).to_seconds(), t1 = (e.end - origin_).to_seconds();
    listed_.emplace_back(t0, t1);
    episodes_->addItem(
        QString("%1 s  %2 %3  %4, ended %5%6")
            .arg(t0, 0, 'f', 2)
            .arg(team_name(e.robot.team))
            .arg(e.robot.id)
            .arg(analyzers::to_string(e.observed))
            .arg(analyzers::to_string(e.end_reason))
            .arg(e.sda_skill ? QString("; SDA chose %1").arg(QString::fromStdString(*e.sda_skill))
                             : QString()));
  }
  if (!listed_.empty()) Q_EMIT seekRequested(listed_.front().first);
}

std::vector<double> Table1Panel::listed_times() const {
  std::vector<double> out;
  for (const auto& s : listed_) out.push_back(s.first);
  return out;
}

}  // namespace skillscope::ui
