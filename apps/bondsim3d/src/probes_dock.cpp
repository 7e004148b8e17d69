#include "probes_dock.h"

#include <QHeaderView>
#include <QTableWidget>

#include "scene_document.h"

namespace bondsim::viewer {

ProbesDock::ProbesDock(QWidget* parent)
    : QDockWidget(tr("Probes"), parent), table_(new QTableWidget(0, 4)) {
  setObjectName("probesDock");
  table_->setHorizontalHeaderLabels({tr("probe"), tr("x (m)"), tr("y (m)"), tr("z (m)")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  setWidget(table_);
}

void ProbesDock::setDocument(SceneDocument* document) {
  if (document_ != nullptr) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (document_ != nullptr) {
    connect(document_, &SceneDocument::sceneRebuilt, this, &ProbesDock::refresh);
    connect(document_, &SceneDocument::sceneRefreshed, this, &ProbesDock::refresh);
    connect(document_, &SceneDocument::jointsChanged, this, &ProbesDock::refresh);
  }
  refresh();
}

void ProbesDock::refresh() {
  const auto probes = document_ != nullptr ? document_->probes() : std::vector<ProbeReading>{};
  table_->setRowCount(static_cast<int>(probes.size()));
  for (int r = 0; r < static_cast<int>(probes.size()); ++r) {
    const ProbeReading& p = probes[static_cast<size_t>(r)];
    const double xyz[3] = {p.world.x, p.world.y, p.world.z};
    table_->setItem(r, 0, new QTableWidgetItem(QString::fromStdString(p.path)));
    for (int c = 0; c < 3; ++c) {
      // 'f' with the C locale: the table shows '.' whatever the UI locale
      table_->setItem(r, c + 1, new QTableWidgetItem(QString::number(xyz[c], 'f', 5)));
    }
  }
}

}  // namespace bondsim::viewer
