#pragma once

#include <QListWidget>
#include <QPointer>
#include <memory>

#include "model_build.h"

class QThread;

namespace bondsim::modeller {

/// Build: compiles a copy of a model in a worker thread and lists the outcome, either
/// "n differential + m algebraic equations" or the errors (file:line, component); activating
/// an error asks for its component to be shown.
class BuildPanel : public QListWidget {
  Q_OBJECT

 public:
  /// An empty list.
  explicit BuildPanel(QWidget* parent = nullptr);
  ~BuildPanel() override;
  /// Starts building a copy of `model`, which `source` (e.g. its ModelDocument) holds; false
  /// when a build is already running.
  bool start(const bondgraph::Model& model, QObject* source = nullptr);
  /// What holds the model last built (null when it is gone or was not given).
  QObject* source() const { return source_; }
  /// True while a build runs.
  bool isBuilding() const { return thread_ != nullptr; }
  /// The last result.
  const BuildResult& result() const { return result_; }
  /// Reports (as errorActivated) the error in row `row`.
  void activateError(int row);

 Q_SIGNALS:
  /// The build ended (see result()).
  void finished(bool ok);
  /// The user picked an error.
  void errorActivated(const bondsim::modeller::BuildError& error);

 private:
  QThread* thread_ = nullptr;
  std::shared_ptr<BuildResult> pending_;
  BuildResult result_;
  QPointer<QObject> source_;
};

}  // namespace bondsim::modeller
