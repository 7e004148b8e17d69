// the File > Start Video dialog
#pragma once

#include <QDialog>
#include <QSize>
#include <QStringList>
#include <optional>

#include "video_recording.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace bondsim::viewer {

/// Parses "1280x720" (anything after the size, e.g. " (view)", is ignored); nullopt unless both
/// numbers are in 16-8192.
std::optional<QSize> parseVideoSize(const QString& text);

/// Asks for the output file, size, frame rate, quality and overlays of a recording.
class StartVideoDialog : public QDialog {
  Q_OBJECT

 public:
  /// a dialog filled with `defaults`; `viewSize` is offered as "WxH (view)", `probes` are the
  /// scene's probe paths for the trace
  StartVideoDialog(const RecordingRequest& defaults, QSize viewSize, const QStringList& probes,
                   QWidget* parent = nullptr);
  /// what the fields say now; nullopt with the reason in `error` when a field is not valid
  std::optional<RecordingRequest> request(QString* error = nullptr) const;

  /// the output file field
  QLineEdit* fileEdit() const { return file_; }
  /// the size choice (editable: "WxH")
  QComboBox* sizeBox() const { return size_; }
  /// frames per second
  QSpinBox* fpsBox() const { return fps_; }
  /// the libx264 preset
  QComboBox* presetBox() const { return preset_; }
  /// the CRF
  QSpinBox* qualityBox() const { return crf_; }
  /// the time stamp overlay switch
  QCheckBox* timeStampBox() const { return timeStamp_; }
  /// the probe trace overlay switch
  QCheckBox* traceBox() const { return trace_; }
  /// the probe to trace
  QComboBox* probeBox() const { return probe_; }

 public Q_SLOTS:
  /// accepts only a valid request, else shows why
  void accept() override;

 private:
  QLineEdit* file_;
  QComboBox* size_;
  QSpinBox* fps_;
  QComboBox* preset_;
  QSpinBox* crf_;
  QCheckBox* timeStamp_;
  QCheckBox* trace_;
  QComboBox* probe_;
  QLabel* problem_;
};

}  // namespace bondsim::viewer
