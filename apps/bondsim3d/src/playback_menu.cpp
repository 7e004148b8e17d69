#include "playback_menu.h"

#include <QAction>
#include <QActionGroup>
#include <QMenu>

#include "pipe_controller.h"

namespace bondsim::viewer {

namespace {

// the speed factors offered; 0 takes frames as the simulator sends them
constexpr double kFactors[] = {0.0, 0.1, 0.25, 0.5, 1.0, 2.0, 4.0};

}  // namespace

PlaybackMenu::PlaybackMenu(PipeController* pipe, QMenu* menu, QObject* parent)
    : QObject(parent), pipe_(pipe) {
  pause_ = menu->addAction(tr("&Pause"));
  pause_->setObjectName("pause");
  pause_->setCheckable(true);
  pause_->setShortcut(QKeySequence(Qt::Key_Space));
  pause_->setToolTip(
      tr("Hold the simulator's frames (it waits for the viewer, up to its --viewer-timeout)"));
  connect(pause_, &QAction::toggled, pipe_, &PipeController::setPaused);
  connect(pipe_, &PipeController::pausedChanged, pause_, &QAction::setChecked);

  step_ = menu->addAction(tr("S&tep"), pipe_, &PipeController::step);
  step_->setObjectName("step");
  step_->setShortcut(QKeySequence(Qt::Key_Period));

  QMenu* speed = menu->addMenu(tr("Spee&d"));
  auto* group = new QActionGroup(this);
  for (const double f : kFactors) {
    QAction* a = speed->addAction(f == 0.0 ? tr("As &Sent") : QString::number(f) + "\u00d7");
    a->setCheckable(true);
    a->setData(f);
    group->addAction(a);
    const int index = static_cast<int>(speeds_.size());
    connect(a, &QAction::triggered, this, [this, index] { chooseSpeed(index); });
    speeds_.append(a);
  }
  speeds_.front()->setChecked(true);
  speed->addSeparator();
  slower_ = speed->addAction(tr("S&lower"));
  slower_->setShortcut(QKeySequence(Qt::Key_BracketLeft));
  faster_ = speed->addAction(tr("&Faster"));
  faster_->setShortcut(QKeySequence(Qt::Key_BracketRight));
  // from "as sent" both go to 1x; else one factor down or up, within the list
  const auto current = [this] {
    for (int i = 0; i < speeds_.size(); ++i) {
      if (speeds_[i]->isChecked()) return i;
    }
    return 0;
  };
  const int one = 4;  // kFactors[4] == 1
  connect(slower_, &QAction::triggered, this, [this, current] {
    const int i = current();
    chooseSpeed(i == 0 ? one : std::max(1, i - 1));
  });
  connect(faster_, &QAction::triggered, this, [this, current] {
    const int i = current();
    chooseSpeed(i == 0 ? one : std::min(static_cast<int>(speeds_.size()) - 1, i + 1));
  });
}

void PlaybackMenu::chooseSpeed(int index) {
  speeds_[index]->setChecked(true);
  pipe_->setSpeed(speeds_[index]->data().toDouble());
}

}  // namespace bondsim::viewer
