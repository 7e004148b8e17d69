#include "build_panel.h"

#include <QThread>

#include "diagram_colours.h"
#include "edit_command.h"

namespace bondsim::modeller {

BuildPanel::BuildPanel(QWidget* parent) : QListWidget(parent) {
  connect(this, &QListWidget::itemActivated, this,
          [this](QListWidgetItem* item) { activateError(row(item)); });
  connect(this, &QListWidget::itemClicked, this,
          [this](QListWidgetItem* item) { activateError(row(item)); });
}

BuildPanel::~BuildPanel() {
  if (thread_ != nullptr) thread_->wait();
}

bool BuildPanel::start(const bondgraph::Model& model, QObject* source) {
  if (thread_ != nullptr) return false;
  source_ = source;
  clear();
  addItem(tr("Building %1 ...").arg(QString::fromStdString(model.name)));
  auto copy = std::make_shared<bondgraph::Model>(cloneModel(model));
  auto pending = std::make_shared<BuildResult>();
  pending_ = pending;
  thread_ = QThread::create([copy, pending] { *pending = buildModel(*copy); });
  connect(thread_, &QThread::finished, this, [this] {
    thread_->deleteLater();
    thread_ = nullptr;
    result_ = *pending_;
    clear();
    if (result_.compiled) {
      addItem(tr("Build succeeded: %1").arg(QString::fromStdString(result_.sizeReport)));
      const dae::ModelInfo& info = result_.compiled->info();
      if (info.structuralIndex >= 2) {
        QStringList elements, rows;
        for (const auto& c : info.derivativeCausality) elements << QString::fromStdString(c);
        for (const auto& r : info.differentiatedEquations) rows << QString::fromStdString(r);
        auto* item = new QListWidgetItem(tr("Index %1, reduced to 1: in derivative causality: %2")
                                             .arg(info.structuralIndex)
                                             .arg(elements.join(QStringLiteral(", "))));
        item->setToolTip(tr("Differentiated: %1").arg(rows.join(QStringLiteral("; "))));
        addItem(item);
      }
      for (const dae::AlgebraicLoop& loop : info.algebraicLoops) {
        QStringList components, unknowns;
        for (const auto& c : loop.components) components << QString::fromStdString(c);
        for (const auto& u : loop.unknowns) unknowns << QString::fromStdString(u);
        auto* item = new QListWidgetItem(tr("Algebraic loop of %1 unknowns, solved together: %2")
                                             .arg(loop.unknowns.size())
                                             .arg(components.join(QStringLiteral(", "))));
        item->setToolTip(tr("Unknowns: %1").arg(unknowns.join(QStringLiteral(", "))));
        addItem(item);
      }
    } else {
      for (const auto& e : result_.errors) {
        auto* item = new QListWidgetItem(QString::fromStdString(e.text));
        item->setForeground(diagramColours(palette()).hot);  // a red that reads on the palette
        item->setToolTip(tr("Click to show the component"));
        addItem(item);
      }
    }
    Q_EMIT finished(result_.compiled != nullptr);
  });
  thread_->start();
  return true;
}

void BuildPanel::activateError(int row) {
  if (row < 0 || row >= static_cast<int>(result_.errors.size())) return;
  Q_EMIT errorActivated(result_.errors[row]);
}

}  // namespace bondsim::modeller
