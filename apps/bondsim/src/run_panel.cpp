#include "run_panel.h"

#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <chrono>
#include <limits>
#include <optional>

#include "model_document.h"
#include "plot_panel.h"
#include "simulation_worker.h"

namespace bondsim::modeller {

RunPanel::RunPanel(PlotPanel* plots, QWidget* parent)
    : QWidget(parent),
      plots_(plots),
      progress_(new QProgressBar),
      stop_(new QPushButton(tr("Stop"))),
      link_(new QLabel),
      summary_(new QLabel(tr("No run yet."))),
      timer_(new QTimer(this)) {
  auto* layout = new QVBoxLayout(this);
  auto* row = new QHBoxLayout;
  progress_->setRange(0, 1000);
  progress_->setValue(0);
  row->addWidget(progress_, 1);
  row->addWidget(stop_);
  layout->addLayout(row);
  link_->setWordWrap(true);
  link_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  link_->hide();
  layout->addWidget(link_);
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(summary_);
  layout->addStretch(1);
  stop_->setEnabled(false);
  connect(stop_, &QPushButton::clicked, this, &RunPanel::stop);
  connect(timer_, &QTimer::timeout, this, &RunPanel::drain);
}

RunPanel::~RunPanel() {
  if (worker_ != nullptr) {
    worker_->stop();
    worker_->wait();
  }
}

bool RunPanel::start(const ModelDocument& doc, const RunChoice& choice) {
  if (worker_ != nullptr) return false;
  dae::SolverOptions options;
  options.endTime = choice.run.endTime;
  options.outputInterval = choice.run.outputInterval;
  options.maxStep = choice.run.maxStep;
  options.relativeTolerance = choice.run.relTol;
  options.absoluteTolerance = choice.run.absTol;
  options.suppressAlgebraicErrorTest = choice.run.suppressAlgebraicErrorTest;
  std::optional<coupling::CouplingOptions> viewer;
  if (choice.connectToViewer) {
    viewer.emplace();
    viewer->channel = choice.channel;
    viewer->pacing.fps = choice.framesPerSecond;
    viewer->pacing.mode = choice.pace;
    viewer->pacing.onViewerLost = choice.onViewerLost;
    viewer->connectTimeout =
        std::chrono::milliseconds(static_cast<long>(choice.connectTimeout * 1000));
  }
  worker_ = new SimulationWorker(doc.model(), options, viewer, this);
  worker_->setLiveParameters(live_);
  for (auto& c : pending_) worker_->changeParameter(std::move(c));
  pending_.clear();
  runLive_ = live_;
  powerFlow_ = {};
  source_ = &doc;
  disconnect(sourceChanged_);
  sourceChanged_ = connect(&doc, &ModelDocument::changed, this, [this] { powerFlow_ = {}; });
  link_->setVisible(choice.connectToViewer);
  link_->clear();
  connect(
      worker_, &SimulationWorker::linkStateChanged, this,
      [this](const QString& text) {
        link_->setText(text);
        Q_EMIT linkStateChanged(text);
      },
      Qt::QueuedConnection);
  plotsReady_ = false;
  plotProblem_.clear();
  const std::vector<DisplayInfo> displays = collectDisplays(doc);
  const std::vector<OutputPlace> places = placeOutputs(doc);
  connect(
      worker_, &SimulationWorker::modelBuilt, this,
      [this, displays, places, xy = choice.outputXY] {
        const std::string problem =
            plots_->setUp(displays, worker_->channelNames(), worker_->outputNames(), xy, places);
        plotProblem_ = QString::fromStdString(problem);
        if (!problem.empty()) summary_->setText(tr("Running ... (%1)").arg(plotProblem_));
        plotsReady_ = true;
        parameters_ = worker_->parameters();
        Q_EMIT modelBuilt();
      },
      Qt::QueuedConnection);
  connect(worker_, &QThread::finished, this, [this] {
    if (worker_->built() && !plotsReady_) {
      plots_->setUp({}, worker_->channelNames(), worker_->outputNames());
      plotsReady_ = true;
    }
    drain();
    powerFlow_ = worker_->powerFlow();
    const bool ok = worker_->error().empty();
    summary_->setText(
        ok ? tr("Run finished: %1").arg(QString::fromStdString(worker_->statisticsText()))
           : tr("Run failed: %1").arg(QString::fromStdString(worker_->error())));
    if (!plotProblem_.isEmpty()) summary_->setText(summary_->text() + "\n" + plotProblem_);
    timer_->stop();
    stop_->setEnabled(false);
    worker_->deleteLater();
    worker_ = nullptr;
    Q_EMIT finished(ok);
  });
  summary_->setText(tr("Running ..."));
  progress_->setValue(0);
  stop_->setEnabled(true);
  timer_->start(std::max(10, 1000 / std::max(1, choice.framesPerSecond)));
  worker_->start();
  return true;
}

void RunPanel::stop() {
  if (worker_ != nullptr) worker_->stop();
}

bool RunPanel::changeParameter(const QString& name, double value) {
  if (worker_ == nullptr) return false;
  scheduleChange({-std::numeric_limits<double>::infinity(), name.toStdString(), value});
  return true;
}

void RunPanel::scheduleChange(dae::ParameterChange change) {
  if (worker_ != nullptr)
    worker_->changeParameter(std::move(change));
  else
    pending_.push_back(std::move(change));
}

void RunPanel::drain() {
  if (worker_ == nullptr || !plotsReady_) return;
  for (const auto& c : worker_->takeChanges()) {
    const QString name = QString::fromStdString(c.name);
    plots_->addMarker(c.time, QString("%1 = %2").arg(name).arg(c.value, 0, 'g', 6));
    Q_EMIT parameterChanged(name, c.value, c.time);
  }
  std::vector<coupling::RowReply> replies;
  const auto rows = worker_->takeRows(&replies);
  if (rows.empty()) return;
  plots_->addRows(rows);
  if (!replies.empty()) plots_->addReplies(worker_->probeSources(), replies);
  plots_->refresh();
  const double end = worker_->options().endTime;
  progress_->setValue(static_cast<int>(std::clamp(rows.back().time / end, 0.0, 1.0) * 1000));
}

QString RunPanel::summary() const {
  return summary_->text();
}

QString RunPanel::linkState() const {
  return link_->text();
}

}  // namespace bondsim::modeller
