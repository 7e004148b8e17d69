#pragma once

#include <QListWidget>
#include <vector>

namespace bondsim::ui {

/// The legend of a plot: one entry per curve with a sample of its pen (seriesPen) and its name;
/// a hidden curve's entry is greyed. Beside the chart it is one column as wide as the longest
/// name (at most 220 px); under it the entries flow in rows (at most three).
class PlotLegend : public QListWidget {
  Q_OBJECT

 public:
  /// An empty legend.
  explicit PlotLegend(QWidget* parent = nullptr);
  /// Lists `names`, entry i drawn with palette pen `pens[i]`, all shown.
  void setEntries(const QStringList& names, const std::vector<std::size_t>& pens);
  /// Greys entry `i` out (`shown` false) or draws it in full.
  void setShown(int i, bool shown);
  /// Puts the entries in one column (beside the chart) or in rows (`below` it).
  void setBelow(bool below);

 Q_SIGNALS:
  /// Entry `i` was clicked.
  void entryClicked(int i);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void style(int i);

  std::vector<std::size_t> pens_;
  std::vector<bool> shown_;
  int columnWidth_ = 0;  ///< px, beside the chart
  bool below_ = false;
};

}  // namespace bondsim::ui
