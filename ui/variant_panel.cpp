#include "ui/variant_panel.h"

#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QVBoxLayout>

#include "analyzers/replay/variant_lanes.h"

namespace skillscope::ui {
namespace {

QString clock(double t) {
  const double s = std::max(0.0, t);
  const int m = static_cast<int>(s / 60);
  return QString("%1:%2").arg(m).arg(s - 60 * m, 5, 'f', 2, QChar('0'));
}

QString yes_no(const std::optional<analyzers::VariantDecision>& d, bool v) {
  return d ? (v ? "yes" : "no") : "-";
}

QTableWidgetItem* item(const QString& text, const QVariant& sort = {}) {
  auto* i = new QTableWidgetItem(text);
  if (sort.isValid()) i->setData(Qt::UserRole, sort);
  i->setFlags(i->flags() & ~Qt::ItemIsEditable);
  return i;
}

}  // namespace

VariantPanel::VariantPanel(SeekFn seek, CursorFn cursor, QWidget* parent)
    : QWidget(parent), seek_(std::move(seek)), cursor_(std::move(cursor)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  header_ = new QLabel(tr("No variant open: File > Open variant config, or --variant B.pbtxt"));
  header_->setWordWrap(true);
  header_->setTextFormat(Qt::RichText);
  layout->addWidget(header_);
  auto* buttons = new QHBoxLayout;
  prev_ = new QPushButton(tr("Previous divergence"));
  next_ = new QPushButton(tr("Next divergence"));
  prev_->setToolTip(tr("The divergent span before the cursor (Ctrl+Shift+D)"));
  next_->setToolTip(tr("The next divergent span after the cursor (Ctrl+D)"));
  buttons->addWidget(prev_);
  buttons->addWidget(next_);
  buttons->addStretch(1);
  layout->addLayout(buttons);
  connect(prev_, &QPushButton::clicked, this, [this] { step(cursor_(), false); });
  connect(next_, &QPushButton::clicked, this, [this] { step(cursor_(), true); });
  table_ = new QTableWidget(0, kColumns);
  table_->setHorizontalHeaderLabels({tr("start"), tr("end"), tr("carrier"), tr("A skill"),
                                     tr("B skill"), tr("A E"), tr("B E"), tr("A A"), tr("B A"),
                                     tr("A P"), tr("B P")});
  table_->setToolTip(
      tr("Spans where config A (the window's) and B chose differently, each side's decision on "
         "the span's first frame; click a row to go there"));
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->verticalHeader()->setVisible(false);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  layout->addWidget(table_, 1);
  connect(table_, &QTableWidget::cellClicked, this, [this](int row, int) {
    if (!shown_ || row < 0 || static_cast<std::size_t>(row) >= shown_->spans.size()) return;
    seek_(table_->item(row, kStart)->data(Qt::UserRole).toDouble());
  });
  timer_.setInterval(100);
  connect(&timer_, &QTimer::timeout, this, &VariantPanel::poll);
}

VariantPanel::~VariantPanel() = default;

void VariantPanel::open(std::shared_ptr<const replay::ReplaySession> session,
                        replay::VariantOptions options) {
  close();
  run_ = std::make_unique<replay::VariantRun>(std::move(session), std::move(options));
  timer_.start();
  poll();
}

void VariantPanel::close() {
  timer_.stop();
  run_.reset();
  shown_.reset();
  progress_ = {};
  table_->setRowCount(0);
  header_->setText(tr("No variant open: File > Open variant config, or --variant B.pbtxt"));
  Q_EMIT changed();
}

void VariantPanel::poll() {
  if (!run_) return;
  const auto p = run_->progress();
  const bool moved = p.decisions != progress_.decisions || p.done != progress_.done;
  progress_ = p;
  if (auto r = run_->result(); r != shown_) {
    shown_ = std::move(r);
    fill_table();
    Q_EMIT changed();
  }
  if (moved) Q_EMIT progressed();
  if (p.done && shown_ && shown_->final) timer_.stop();
}

QString VariantPanel::status() const {
  if (!run_) return {};
  const QString name = QFileInfo(QString::fromStdString(run_->options().name)).fileName();
  if (!progress_.decided)
    return tr("variant %1: deciding, %2 decisions").arg(name).arg(progress_.decisions);
  if (!progress_.done) return tr("variant %1: waiting for A's decisions").arg(name);
  return tr("variant %1: agreement %2%, %3 divergent spans")
      .arg(name)
      .arg(100 * (shown_ ? shown_->agreement() : 1.0), 0, 'f', 1)
      .arg(shown_ ? shown_->spans.size() : 0);
}

bool VariantPanel::step(double t, bool forward) {
  if (!shown_) return false;
  const auto at = replay::next_divergence(shown_->spans, t, forward);
  if (!at) return false;
  for (std::size_t i = 0; i < shown_->spans.size(); ++i) {
    if (shown_->spans[i].t_start == *at) {
      table_->selectRow(static_cast<int>(i));
      table_->scrollToItem(table_->item(static_cast<int>(i), 0));
      break;
    }
  }
  seek_(*at);
  return true;
}

void VariantPanel::fill_table() {
  const auto& r = *shown_;
  const auto& o = run_->options();
  QString head = tr("<b>A</b> the window's config &nbsp; <b>B</b> %1<br>")
                     .arg(QString::fromStdString(o.name).toHtmlEscaped());
  if (r.final || r.stored) {
    head += tr("agreement %1% over %2 carrier frames, %3 divergent spans; spans %4")
                .arg(100 * r.agreement(), 0, 'f', 1)
                .arg(r.carrier_frames)
                .arg(r.spans.size())
                .arg(r.stored ? tr("from %1").arg(QString::fromStdString(r.source).toHtmlEscaped())
                              : tr("computed here"));
  } else {
    head += tr("computing B's decisions on a worker thread...");
  }
  header_->setText(head);
  table_->setSortingEnabled(false);
  table_->setRowCount(static_cast<int>(r.spans.size()));
  for (int i = 0; i < static_cast<int>(r.spans.size()); ++i) {
    const auto& s = r.spans[static_cast<std::size_t>(i)];
    const auto& a = s.baseline;
    const auto& b = s.variant;
    table_->setItem(i, kStart, item(clock(s.t_start), s.t_start));
    table_->setItem(i, kEnd, item(clock(s.t_end), s.t_end));
    table_->setItem(i, kCarrier, item(QString("%1 %2").arg(world::team_name(s.team)).arg(s.robot)));
    table_->setItem(i, kSkillA, item(replay::side_skill(a)));
    table_->setItem(i, kSkillB, item(replay::side_skill(b)));
    table_->setItem(i, kEA, item(a ? QString::number(a->e, 'f', 2) : "-"));
    table_->setItem(i, kEB, item(b ? QString::number(b->e, 'f', 2) : "-"));
    table_->setItem(i, kAA, item(yes_no(a, a && a->aligned)));
    table_->setItem(i, kAB, item(yes_no(b, b && b->aligned)));
    table_->setItem(i, kPA, item(yes_no(a, a && a->threat)));
    table_->setItem(i, kPB, item(yes_no(b, b && b->threat)));
  }
}

}  // namespace skillscope::ui
