// The bookmarks panel: the current time marked with a note, a colour and tags, kept in a
// sidecar file named after the log's content hash (replay::BookmarkFile), listed here,
// stepped through and exported as CSV or JSON.
#pragma once

#include <QListWidget>
#include <QString>
#include <QWidget>
#include <optional>

#include "analyzers/replay/bookmarks.h"

namespace skillscope::ui {

class BookmarksPanel : public QWidget {
  Q_OBJECT

 public:
  // `dir`: where the sidecar files are kept.
  explicit BookmarksPanel(QString dir, QWidget* parent = nullptr);
  // Loads the bookmarks of the log at `log_path`; false (the message kept) when its hash
  // or its sidecar cannot be read.
  bool open_log(const QString& log_path);
  bool add(double t, const QString& note, const QString& colour = "#ffb000",
           const QStringList& tags = {});
  bool remove(int index);
  // The time of the bookmark after / before t.
  std::optional<double> step(double t, bool forward) const;
  bool export_to(const QString& path) const;  // .csv, else JSON

  const replay::BookmarkFile& file() const { return file_; }
  QString sidecar() const { return sidecar_; }
  QString error() const { return error_; }
  QListWidget* list() const { return list_; }

 Q_SIGNALS:
  void seekRequested(double t);
  void addRequested();  // the Add button: the window asks for the note at its time

 private:
  bool save();
  void rebuild();
  QString dir_;
  QString sidecar_;
  QString error_;
  replay::BookmarkFile file_;
  bool open_ = false;
  QListWidget* list_ = nullptr;
};

}  // namespace skillscope::ui
