#include "run_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <charconv>
#include <optional>

#include "bondsim/ipc/channel_error.h"
#include "bondsim/ipc/channel_name.h"

namespace bondsim::modeller {

namespace {

QString text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return QString::fromLatin1(buf, static_cast<int>(r.ptr - buf));
}

// locale-independent number, or nullopt
std::optional<double> number(const QLineEdit* e) {
  const std::string s = e->text().trimmed().toStdString();
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace

RunDialog::RunDialog(const bondgraph::RunSettings& run, QWidget* parent, const QString& model)
    : QDialog(parent),
      base_(run),
      model_(model),
      end_(new QLineEdit(text(run.endTime))),
      interval_(new QLineEdit(text(run.outputInterval))),
      maxStep_(new QLineEdit(text(run.maxStep))),
      atol_(new QLineEdit(text(run.absTol))),
      rtol_(new QLineEdit(text(run.relTol))),
      channel_(new QLineEdit),
      outputXY_(new QLineEdit),
      fps_(new QSpinBox),
      viewer_(new QCheckBox(tr("Connect to the 3D viewer"))),
      pace_(new QComboBox),
      loss_(new QComboBox),
      error_(new QLabel),
      buttons_(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel)) {
  setWindowTitle(tr("Run"));
  QSettings settings;
  fps_->setRange(1, 120);
  fps_->setValue(settings.value("run/fps", 20).toInt());  // the CLI's default too
  viewer_->setChecked(settings.value("run/connectViewer", false).toBool());
  channel_->setPlaceholderText(QString::fromStdString(ipc::defaultChannelName()));
  channel_->setText(settings.value("run/channel", QString()).toString());
  pace_->addItem(tr("Realtime: one simulated second per second"), "realtime");
  pace_->addItem(tr("Fast: as fast as the viewer answers"), "fast");
  pace_->setCurrentIndex(settings.value("run/pace").toString() == "fast" ? 1 : 0);
  loss_->addItem(tr("Stop the run"), "stop");
  loss_->addItem(tr("Continue without the viewer"), "continue");
  loss_->setCurrentIndex(settings.value("run/onViewerLost").toString() == "continue" ? 1 : 0);
  outputXY_->setPlaceholderText(tr("e.g. Xc:Yc, Xref:Yref"));
  outputXY_->setText(settings.value("run/outputXY/" + model_).toString());
  auto* form = new QFormLayout(this);
  form->addRow(tr("Simulation time [s]"), end_);
  form->addRow(tr("Output interval [s]"), interval_);
  form->addRow(tr("Maximum step [s] (0 = no limit)"), maxStep_);
  form->addRow(tr("Absolute error"), atol_);
  form->addRow(tr("Relative error"), rtol_);
  form->addRow(tr("X-Y plot of outputs"), outputXY_);
  form->addRow(tr("Frames per second"), fps_);
  form->addRow(viewer_);
  form->addRow(tr("Pipe name"), channel_);
  form->addRow(tr("Pacing"), pace_);
  form->addRow(tr("If the viewer is lost"), loss_);
  error_->setStyleSheet("color: #b00000");
  form->addRow(error_);
  form->addRow(buttons_);
  for (QLineEdit* e : {end_, interval_, maxStep_, atol_, rtol_, channel_, outputXY_})
    connect(e, &QLineEdit::textChanged, this, &RunDialog::validate);
  // the pipe options matter only when connecting
  const auto enableViewerOptions = [this] {
    for (QWidget* w : std::initializer_list<QWidget*>{channel_, pace_, loss_})
      w->setEnabled(viewer_->isChecked());
    validate();
  };
  connect(viewer_, &QCheckBox::toggled, this, enableViewerOptions);
  enableViewerOptions();
  connect(buttons_, &QDialogButtonBox::accepted, this, [this] {
    saveSettings();
    accept();
  });
  connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
  validate();
}

QLineEdit* RunDialog::field(const QString& name) const {
  if (name == "end") return end_;
  if (name == "interval") return interval_;
  if (name == "max-step") return maxStep_;
  if (name == "atol") return atol_;
  if (name == "rtol") return rtol_;
  if (name == "channel") return channel_;
  if (name == "outputs-xy") return outputXY_;
  return nullptr;
}

void RunDialog::validate() {
  QString problem;
  const auto need = [&](QLineEdit* e, const QString& what, bool zeroAllowed) {
    const auto v = number(e);
    if (problem.isEmpty() && (!v || *v < 0 || (!zeroAllowed && *v == 0)))
      problem = tr("%1 must be a number %2 0").arg(what, zeroAllowed ? ">=" : ">");
  };
  need(end_, tr("simulation time"), false);
  need(interval_, tr("output interval"), false);
  need(maxStep_, tr("maximum step"), true);
  need(atol_, tr("absolute error"), false);
  need(rtol_, tr("relative error"), false);
  std::string pairsError;
  if (problem.isEmpty() && !parseOutputPairs(outputXY_->text().toStdString(), pairsError))
    problem = tr("x-y plot of outputs: %1").arg(QString::fromStdString(pairsError));
  const QString pipe = channel_->text().trimmed();
  if (problem.isEmpty() && viewer_->isChecked() && !pipe.isEmpty()) {
    try {
      ipc::validateChannelName(pipe.toStdString());
    } catch (const ipc::ChannelError& e) {
      problem = tr("pipe name: %1").arg(QString::fromStdString(e.what()));
    }
  }
  error_->setText(problem);
  buttons_->button(QDialogButtonBox::Ok)->setEnabled(problem.isEmpty());
}

bool RunDialog::isValid() const {
  return error_->text().isEmpty();
}

QString RunDialog::errorText() const {
  return error_->text();
}

RunChoice RunDialog::choice() const {
  RunChoice c;
  c.run = base_;
  c.run.endTime = number(end_).value_or(c.run.endTime);
  c.run.outputInterval = number(interval_).value_or(c.run.outputInterval);
  c.run.maxStep = number(maxStep_).value_or(c.run.maxStep);
  c.run.absTol = number(atol_).value_or(c.run.absTol);
  c.run.relTol = number(rtol_).value_or(c.run.relTol);
  c.framesPerSecond = fps_->value();
  c.connectToViewer = viewer_->isChecked();
  c.channel = channel_->text().trimmed().toStdString();
  c.pace = pace_->currentIndex() == 1 ? ipc::PacingMode::Fast : ipc::PacingMode::Realtime;
  c.onViewerLost =
      loss_->currentIndex() == 1 ? ipc::ViewerLossPolicy::Continue : ipc::ViewerLossPolicy::Stop;
  std::string ignored;
  c.outputXY = parseOutputPairs(outputXY_->text().toStdString(), ignored).value_or(c.outputXY);
  return c;
}

void RunDialog::saveSettings() const {
  QSettings settings;
  settings.setValue("run/fps", fps_->value());
  settings.setValue("run/connectViewer", viewer_->isChecked());
  settings.setValue("run/channel", channel_->text().trimmed());
  settings.setValue("run/pace", pace_->currentData().toString());
  settings.setValue("run/onViewerLost", loss_->currentData().toString());
  settings.setValue("run/outputXY/" + model_, outputXY_->text().trimmed());
}

}  // namespace bondsim::modeller
