#include "probe_feedback.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <algorithm>
#include <cctype>
#include <cmath>

#include "bondsim/ui/plot_widget.h"

namespace bondsim::modeller {

namespace {

// "1 frame", "0.75 frames": three significant digits, the same in every locale
QString frames(double v) {
  return QString::number(v, 'g', 3) + (v == 1.0 ? " frame" : " frames");
}

}  // namespace

ProbeFeedback::ProbeFeedback(const std::vector<double>& times,
                             const std::vector<std::vector<double>>& columns,
                             const std::vector<RunVariable>& variables,
                             std::vector<coupling::ProbeSource> probes, QWidget* parent)
    : QWidget(parent),
      times_(times),
      columns_(columns),
      variables_(variables),
      probes_(std::move(probes)),
      held_(probes_.size()),
      probeBox_(new QComboBox),
      modelBox_(new QComboBox),
      delayLabel_(new QLabel),
      plot_(new ui::PlotWidget) {
  setObjectName("Probe feedback");
  plot_->setObjectName("Probe feedback");
  for (const auto& p : probes_)
    probeBox_->addItem(QString::fromStdString(p.name + " (" + p.entry + ")"));
  for (const auto& v : variables_) modelBox_->addItem(QString::fromStdString(v.name));
  // the first probe coordinate, and the output named after its axis (Xc for an x)
  const auto probe = std::find_if(probes_.begin(), probes_.end(),
                                  [](const coupling::ProbeSource& p) { return p.probe >= 0; });
  if (probe != probes_.end()) {
    probeBox_->setCurrentIndex(static_cast<int>(probe - probes_.begin()));
    const char axis = static_cast<char>('x' + probe->coordinate);
    const auto named = std::find_if(variables_.begin(), variables_.end(), [&](const auto& v) {
      return v.fromOutputs && !v.name.empty() && std::tolower(v.name[0]) == axis;
    });
    if (named != variables_.end()) modelBox_->setCurrentIndex(int(named - variables_.begin()));
  }
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel(tr("Viewer's value:")));
  row->addWidget(probeBox_);
  row->addWidget(new QLabel(tr("against the model's:")));
  row->addWidget(modelBox_);
  row->addStretch(1);
  layout->addLayout(row);
  delayLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(delayLabel_);
  layout->addWidget(plot_, 1);
  connect(probeBox_, &QComboBox::currentIndexChanged, this, &ProbeFeedback::rebuild);
  connect(modelBox_, &QComboBox::currentIndexChanged, this, &ProbeFeedback::rebuild);
  rebuild();
}

void ProbeFeedback::addReplies(const std::vector<coupling::RowReply>& replies) {
  for (const auto& r : replies) {
    stats_.add(r);
    for (std::size_t p = 0; p < probes_.size(); ++p)
      held_[p].push_back(p < r.values.size() ? r.values[p] : std::nan(""));
  }
}

QString ProbeFeedback::delayText() const {
  if (stats_.rows() == 0) return tr("Reply delay: no reply yet");
  return tr("Reply delay: mean %1, max %2 (%3 rows)")
      .arg(frames(stats_.meanFrames()), frames(stats_.maxFrames()))
      .arg(stats_.rows());
}

bool ProbeFeedback::setPair(const std::string& probe, const std::string& variable) {
  const auto p = std::find_if(probes_.begin(), probes_.end(),
                              [&](const coupling::ProbeSource& s) { return s.name == probe; });
  const auto v = std::find_if(variables_.begin(), variables_.end(),
                              [&](const RunVariable& r) { return r.name == variable; });
  if (p == probes_.end() || v == variables_.end()) return false;
  const QSignalBlocker blockProbe(probeBox_), blockModel(modelBox_);
  probeBox_->setCurrentIndex(static_cast<int>(p - probes_.begin()));
  modelBox_->setCurrentIndex(static_cast<int>(v - variables_.begin()));
  rebuild();
  return true;
}

void ProbeFeedback::rebuild() {
  const int p = probeBox_->currentIndex(), v = modelBox_->currentIndex();
  ui::PlotData data;
  data.xLabel = "time [s]";
  if (p >= 0 && v >= 0) {
    const auto& probe = probes_[static_cast<std::size_t>(p)];
    const auto& var = variables_[static_cast<std::size_t>(v)];
    data.title = probe.name + " from the viewer against " + var.name + " of the model";
    ui::PlotSeries back{probe.name + " (viewer)", {}, {}};
    back.unit = probe.probe >= 0 ? "m" : "s";
    ui::PlotSeries own{var.name + " (model)", {}, {}};
    own.unit = var.unit;
    own.quantity = var.quantity;
    data.series = {back, own};
  }
  plot_->setData(data);
  plotted_ = 0;
  refresh();
}

void ProbeFeedback::refresh() {
  const int p = probeBox_->currentIndex(), v = modelBox_->currentIndex();
  if (p >= 0 && v >= 0) {
    const auto& held = held_[static_cast<std::size_t>(p)];
    const auto& own = columns_[static_cast<std::size_t>(v)];
    const std::size_t rows = std::min({held.size(), own.size(), times_.size()});
    for (; plotted_ < rows; ++plotted_) {
      if (!std::isnan(held[plotted_])) plot_->appendPoint(0, times_[plotted_], held[plotted_]);
      plot_->appendPoint(1, times_[plotted_], own[plotted_]);
    }
    plot_->refresh();
  }
  delayLabel_->setText(delayText());
}

}  // namespace bondsim::modeller
