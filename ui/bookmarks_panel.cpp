#include "ui/bookmarks_panel.h"

#include <QFile>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QPainter>
#include <QPushButton>
#include <QVBoxLayout>

#include "analyzers/log_analysis.h"

namespace skillscope::ui {
namespace {

QIcon dot(const QString& colour) {
  QPixmap pm(12, 12);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setRenderHint(QPainter::Antialiasing);
  p.setBrush(QColor(colour));
  p.setPen(Qt::NoPen);
  p.drawEllipse(QRectF(1, 1, 10, 10));
  return QIcon(pm);
}

}  // namespace

BookmarksPanel::BookmarksPanel(QString dir, QWidget* parent)
    : QWidget(parent), dir_(std::move(dir)) {
  list_ = new QListWidget;
  list_->setToolTip(tr("Click a bookmark to go there"));
  connect(list_, &QListWidget::itemClicked, this, [this](QListWidgetItem* i) {
    const int r = list_->row(i);
    if (r >= 0 && r < static_cast<int>(file_.bookmarks.size()))
      Q_EMIT seekRequested(file_.bookmarks[r].t);
  });
  auto* add_button = new QPushButton(tr("Add..."));
  add_button->setToolTip(tr("Bookmark the current time (Ctrl+B)"));
  connect(add_button, &QPushButton::clicked, this, &BookmarksPanel::addRequested);
  auto* remove_button = new QPushButton(tr("Remove"));
  connect(remove_button, &QPushButton::clicked, this, [this] { remove(list_->currentRow()); });
  auto* export_button = new QPushButton(tr("Export..."));
  export_button->setToolTip(tr("Save the bookmarks as CSV or JSON"));
  connect(export_button, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export bookmarks"), "bookmarks.csv",
                                                      tr("CSV (*.csv);;JSON (*.json)"));
    if (!path.isEmpty()) export_to(path);
  });
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(add_button);
  buttons->addWidget(remove_button);
  buttons->addStretch(1);
  buttons->addWidget(export_button);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(buttons);
  layout->addWidget(list_, 1);
}

bool BookmarksPanel::open_log(const QString& log_path) {
  open_ = false;
  file_ = {};
  rebuild();
  auto hash = analyzers::log_content_hash(log_path.toStdString());
  if (!hash) {
    error_ = QString::fromStdString(hash.error().to_string());
    return false;
  }
  sidecar_ = QString::fromStdString(replay::bookmark_sidecar_path(dir_.toStdString(), *hash));
  auto f = replay::load_bookmarks(sidecar_.toStdString(), *hash);
  if (!f) {
    error_ = QString::fromStdString(f.error().to_string());
    return false;
  }
  file_ = std::move(*f);
  file_.log_path = log_path.toStdString();
  open_ = true;
  error_.clear();
  rebuild();
  return true;
}

bool BookmarksPanel::add(double t, const QString& note, const QString& colour,
                         const QStringList& tags) {
  if (!open_) return false;
  replay::Bookmark b{t,
                     note.toStdString(),
                     QColor(colour).isValid() ? QColor(colour).name().toStdString() : "#ffb000",
                     {}};
  for (const QString& tag : tags) {
    if (!tag.trimmed().isEmpty()) b.tags.push_back(tag.trimmed().toStdString());
  }
  replay::add_bookmark(file_, std::move(b));
  rebuild();
  return save();
}

bool BookmarksPanel::remove(int index) {
  if (!open_ || index < 0 || index >= static_cast<int>(file_.bookmarks.size())) return false;
  file_.bookmarks.erase(file_.bookmarks.begin() + index);
  rebuild();
  return save();
}

std::optional<double> BookmarksPanel::step(double t, bool forward) const {
  auto i = replay::next_bookmark(file_, t, forward);
  if (!i) return std::nullopt;
  return file_.bookmarks[*i].t;
}

bool BookmarksPanel::export_to(const QString& path) const {
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate)) return false;
  const std::string text = path.endsWith(".csv", Qt::CaseInsensitive)
                               ? replay::bookmarks_csv(file_)
                               : replay::bookmarks_json(file_);
  return f.write(text.data(), static_cast<qint64>(text.size())) == static_cast<qint64>(text.size());
}

bool BookmarksPanel::save() {
  if (auto s = replay::save_bookmarks(sidecar_.toStdString(), file_); !s) {
    error_ = QString::fromStdString(s.error().to_string());
    return false;
  }
  return true;
}

void BookmarksPanel::rebuild() {
  list_->clear();
  for (const auto& b : file_.bookmarks) {
    QString tags;
    for (const auto& t : b.tags) tags += QString(" #%1").arg(QString::fromStdString(t));
    auto* i = new QListWidgetItem(
        dot(QString::fromStdString(b.colour)),
        QString("%1 s  %2%3").arg(b.t, 0, 'f', 2).arg(QString::fromStdString(b.note), tags));
    list_->addItem(i);
  }
}

}  // namespace skillscope::ui
