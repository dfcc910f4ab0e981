// The events panel's table model: the rows the filter kept, over a shared row list.
#pragma once

#include <QAbstractTableModel>
#include <memory>
#include <vector>

#include "analyzers/replay/event_query.h"

namespace skillscope::ui {

class EventTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  explicit EventTableModel(QObject* parent = nullptr) : QAbstractTableModel(parent) {}
  void set_rows(std::shared_ptr<const std::vector<replay::EventRow>> rows,
                std::vector<std::size_t> shown);
  const replay::EventRow* row_at(int r) const;
  const std::vector<std::size_t>& shown() const { return shown_; }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation o, int role) const override;
  void sort(int column, Qt::SortOrder order) override;

 private:
  std::shared_ptr<const std::vector<replay::EventRow>> rows_;
  std::vector<std::size_t> shown_;
};

}  // namespace skillscope::ui
