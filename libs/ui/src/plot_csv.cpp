#include "bondsim/ui/plot_csv.h"

#include <QStringList>
#include <algorithm>
#include <charconv>

namespace bondsim::ui {

namespace {

// locale-independent shortest text of a number
QString numberText(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return QString::fromLatin1(buf, static_cast<int>(r.ptr - buf));
}

QString csvField(const std::string& s) {
  QString q = QString::fromStdString(s);
  if (q.contains(',') || q.contains('"')) q = '"' + q.replace("\"", "\"\"") + '"';
  return q;
}

}  // namespace

QString plotCsv(const PlotData& data) {
  bool sharedX = !data.series.empty();
  for (const auto& s : data.series) sharedX = sharedX && s.x == data.series.front().x;
  QString text;
  if (sharedX) {
    text += csvField(data.xLabel.empty() ? "x" : data.xLabel);
    for (const auto& s : data.series) text += ',' + csvField(s.name);
    text += '\n';
    for (std::size_t k = 0; k < data.series.front().x.size(); ++k) {
      text += numberText(data.series.front().x[k]);
      for (const auto& s : data.series) text += ',' + numberText(s.y[k]);
      text += '\n';
    }
    return text;
  }
  // curves on their own abscissae: one x/y column pair each
  std::size_t rows = 0;
  for (const auto& s : data.series) {
    text += (text.isEmpty() ? "" : ",") + csvField(s.name + ".x") + ',' + csvField(s.name + ".y");
    rows = std::max(rows, s.x.size());
  }
  text += '\n';
  for (std::size_t k = 0; k < rows; ++k) {
    QStringList cells;
    for (const auto& s : data.series) {
      cells << (k < s.x.size() ? numberText(s.x[k]) : QString());
      cells << (k < s.y.size() ? numberText(s.y[k]) : QString());
    }
    text += cells.join(',') + '\n';
  }
  return text;
}

}  // namespace bondsim::ui
