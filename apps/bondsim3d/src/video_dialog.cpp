#include "video_dialog.h"

#include "viewer_palette.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>

namespace bondsim::viewer {

std::optional<QSize> parseVideoSize(const QString& text) {
  static const QRegularExpression pattern(R"(^\s*(\d{1,5})\s*[xX]\s*(\d{1,5})\b)");
  const QRegularExpressionMatch m = pattern.match(text);
  if (!m.hasMatch()) return std::nullopt;
  const int w = m.captured(1).toInt();
  const int h = m.captured(2).toInt();
  if (w < 16 || h < 16 || w > 8192 || h > 8192) return std::nullopt;
  return QSize(w, h);
}

StartVideoDialog::StartVideoDialog(const RecordingRequest& defaults, QSize viewSize,
                                   const QStringList& probes, QWidget* parent)
    : QDialog(parent),
      file_(new QLineEdit(defaults.file)),
      size_(new QComboBox),
      fps_(new QSpinBox),
      preset_(new QComboBox),
      crf_(new QSpinBox),
      timeStamp_(new QCheckBox(tr("Simulated time stamp"))),
      trace_(new QCheckBox(tr("Trace of probe"))),
      probe_(new QComboBox),
      problem_(new QLabel) {
  setWindowTitle(tr("Start Video"));
  auto* browse = new QPushButton(tr("Browse..."));
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("Video file"), file_->text(),
                                                   tr("MP4 video (*.mp4)"));
    if (!f.isEmpty()) file_->setText(f);
  });
  auto* fileRow = new QHBoxLayout;
  fileRow->addWidget(file_, 1);
  fileRow->addWidget(browse);

  // the view's size first, then the usual video sizes; any WxH can be typed
  size_->setEditable(true);
  if (viewSize.isValid()) {
    size_->addItem(tr("%1x%2 (view)").arg(viewSize.width()).arg(viewSize.height()));
  }
  for (const char* preset : {"640x480", "1280x720", "1920x1080"}) size_->addItem(preset);
  const QString wanted = QString("%1x%2").arg(defaults.width).arg(defaults.height);
  const int at = size_->findText(wanted, Qt::MatchStartsWith);
  if (at >= 0) {
    size_->setCurrentIndex(at);
  } else {
    size_->setEditText(wanted);
  }
  fps_->setRange(1, 240);
  fps_->setValue(defaults.fps);
  fps_->setSuffix(tr(" fps"));
  preset_->addItems({"ultrafast", "superfast", "veryfast", "faster", "fast", "medium"});
  preset_->setCurrentText(defaults.preset);
  preset_->setToolTip(
      tr("libx264 speed: ultrafast costs the least time per frame, slower "
         "presets make smaller files"));
  crf_->setRange(0, 51);
  crf_->setValue(defaults.crf);
  crf_->setToolTip(tr("constant rate factor: lower is better quality and larger files"));
  timeStamp_->setChecked(defaults.timeStamp);
  probe_->addItems(probes);
  trace_->setChecked(defaults.traceProbe >= 0 && !probes.isEmpty());
  trace_->setEnabled(!probes.isEmpty());
  if (defaults.traceProbe >= 0 && defaults.traceProbe < probes.size()) {
    probe_->setCurrentIndex(defaults.traceProbe);
  }
  probe_->setEnabled(trace_->isChecked());
  connect(trace_, &QCheckBox::toggled, probe_, &QWidget::setEnabled);
  problem_->setStyleSheet(QString("color: %1").arg(viewerColours(palette()).warning.name()));
  problem_->hide();

  auto* form = new QFormLayout(this);
  form->addRow(tr("Output file:"), fileRow);
  form->addRow(tr("Size (px):"), size_);
  form->addRow(tr("Frame rate:"), fps_);
  form->addRow(tr("Encoder preset:"), preset_);
  form->addRow(tr("Quality (CRF):"), crf_);
  auto* traceRow = new QHBoxLayout;
  traceRow->addWidget(trace_);
  traceRow->addWidget(probe_, 1);
  form->addRow(tr("Overlays:"), timeStamp_);
  form->addRow(QString(), traceRow);
  form->addRow(problem_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Start"));
  connect(buttons, &QDialogButtonBox::accepted, this, &StartVideoDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
}

std::optional<RecordingRequest> StartVideoDialog::request(QString* error) const {
  RecordingRequest r;
  r.file = file_->text().trimmed();
  if (r.file.isEmpty()) {
    if (error != nullptr) *error = tr("Choose an output file.");
    return std::nullopt;
  }
  const auto size = parseVideoSize(size_->currentText());
  if (!size) {
    if (error != nullptr) {
      *error = tr("The size '%1' is not WxH with both in 16-8192 px.").arg(size_->currentText());
    }
    return std::nullopt;
  }
  r.width = size->width();
  r.height = size->height();
  r.fps = fps_->value();
  r.preset = preset_->currentText();
  r.crf = crf_->value();
  r.timeStamp = timeStamp_->isChecked();
  r.traceProbe = trace_->isChecked() && probe_->count() > 0 ? probe_->currentIndex() : -1;
  return r;
}

void StartVideoDialog::accept() {
  QString error;
  if (!request(&error)) {
    problem_->setText(error);
    problem_->show();
    return;
  }
  QDialog::accept();
}

}  // namespace bondsim::viewer
