#pragma once

#include <QDialog>
#include <string>

#include "bondsim/bondgraph/model.h"
#include "bondsim/ipc/pacing_options.h"
#include "output_pairs.h"

class QCheckBox;
class QComboBox;
class QLineEdit;
class QSpinBox;
class QLabel;
class QDialogButtonBox;

namespace bondsim::modeller {

/// What the Run dialog sets: the model's run settings plus the viewer options.
struct RunChoice {
  bondgraph::RunSettings run;    ///< simulation time, output interval, max step, tolerances
  int framesPerSecond = 20;      ///< frames per simulated second sent to the 3D viewer (as the CLI)
  bool connectToViewer = false;  ///< run connected to a bondsim3d viewer over the pipe
  std::string channel;           ///< the pipe name ("" = $BONDSIM_CHANNEL or "default")
  ipc::PacingMode pace = ipc::PacingMode::Realtime;  ///< realtime, or fast (lock-step)
  ipc::ViewerLossPolicy onViewerLost = ipc::ViewerLossPolicy::Stop;  ///< stop or continue
  double connectTimeout = 10.0;      ///< wait this long for a viewer to answer, s
  std::vector<OutputPair> outputXY;  ///< curves of the "outputs x-y" plot (none: no such tab)
};

/// The Run dialog: simulation time, output interval, maximum step, absolute and relative
/// error, frames per second, whether to connect to the viewer and how (pipe name, pacing, what
/// to do when the viewer is lost) and the x-y plot of named outputs. The viewer options are kept
/// in the application settings, the x-y pairs there per model name; the rest is stored with the
/// model.
class RunDialog : public QDialog {
  Q_OBJECT

 public:
  /// A dialog showing `run` and the stored viewer options (and x-y pairs of model `model`).
  explicit RunDialog(const bondgraph::RunSettings& run, QWidget* parent = nullptr,
                     const QString& model = {});
  /// The values entered (valid when isValid()); settings the dialog does not show (e.g.
  /// suppress-alg) keep the values the dialog was made with.
  RunChoice choice() const;
  /// True when every number is valid and positive where it must be, and the pipe name is valid.
  bool isValid() const;
  /// Stores the viewer options in the application settings.
  void saveSettings() const;
  /// The field for one setting: "end", "interval", "max-step", "atol", "rtol", "channel"
  /// or "outputs-xy".
  QLineEdit* field(const QString& name) const;
  /// The frames-per-second box.
  QSpinBox* fpsBox() const { return fps_; }
  /// The connect-to-viewer box.
  QCheckBox* viewerBox() const { return viewer_; }
  /// The pacing choice: "realtime" (index 0) or "fast".
  QComboBox* paceBox() const { return pace_; }
  /// What to do when the viewer is lost: "stop" (index 0) or "continue".
  QComboBox* lossBox() const { return loss_; }
  /// The error shown under the fields ("" when valid).
  QString errorText() const;

 private:
  void validate();

  bondgraph::RunSettings base_;
  QString model_;
  QLineEdit *end_, *interval_, *maxStep_, *atol_, *rtol_, *channel_, *outputXY_;
  QSpinBox* fps_;
  QCheckBox* viewer_;
  QComboBox *pace_, *loss_;
  QLabel* error_;
  QDialogButtonBox* buttons_;
};

}  // namespace bondsim::modeller
