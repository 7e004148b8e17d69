#include "variables_browser.h"

#include <QHeaderView>
#include <functional>
#include <map>

#include "document_path.h"

namespace bondsim::modeller {

namespace {
constexpr int kIndexRole = Qt::UserRole + 1;
}

VariablesBrowser::VariablesBrowser(QWidget* parent) : QTreeWidget(parent) {
  setObjectName("variables");
  setColumnCount(2);
  setHeaderLabels({tr("Variable"), tr("Unit")});
  // the names in full (a narrow dock scrolls sideways), the units in the room left
  header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  header()->setSectionResizeMode(1, QHeaderView::Stretch);
  header()->setMinimumSectionSize(40);
  setIndentation(12);
  setUniformRowHeights(true);
  setToolTip(tr("Check a variable to plot it (the \"outputs\" plot)"));
  connect(this, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* item, int column) {
    if (filling_ || column != 0 || !item->data(0, kIndexRole).isValid()) return;
    Q_EMIT variableToggled(item->data(0, kIndexRole).toInt(), item->checkState(0) == Qt::Checked);
  });
}

void VariablesBrowser::setVariables(const std::vector<RunVariable>& variables,
                                    const std::vector<bool>& checked) {
  filling_ = true;
  clear();
  items_.clear();
  // one node per component path, made on first use
  std::map<std::vector<std::string>, QTreeWidgetItem*> nodes;
  const std::function<QTreeWidgetItem*(const std::vector<std::string>&)> node =
      [&](const std::vector<std::string>& path) -> QTreeWidgetItem* {
    if (path.empty()) return invisibleRootItem();
    if (auto it = nodes.find(path); it != nodes.end()) return it->second;
    QTreeWidgetItem* parent = node({path.begin(), path.end() - 1});
    auto* item = new QTreeWidgetItem(parent, {QString::fromStdString(path.back())});
    item->setFlags(Qt::ItemIsEnabled);
    item->setToolTip(0, tr("component %1").arg(QString::fromStdString(pathText(path))));
    nodes[path] = item;
    return item;
  };
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const RunVariable& v = variables[i];
    const QString unit = QString::fromStdString(!v.unit.empty()      ? v.unit
                                                : v.quantity.empty() ? std::string()
                                                                     : "(" + v.quantity + ")");
    auto* item = new QTreeWidgetItem(node(v.component), {QString::fromStdString(v.leaf), unit});
    item->setToolTip(1, unit.isEmpty() ? tr("unit not known") : unit);
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
    item->setCheckState(0, i < checked.size() && checked[i] ? Qt::Checked : Qt::Unchecked);
    item->setData(0, kIndexRole, static_cast<int>(i));
    item->setData(0, Qt::UserRole, QString::fromStdString(v.name));
    const QString name = QString::fromStdString(v.name);
    if (!v.fromOutputs)
      item->setToolTip(0, tr("display channel %1").arg(name));
    else if (v.measures.empty())
      item->setToolTip(0, tr("named output %1").arg(name));
    else
      item->setToolTip(0, tr("named output %1 = %2").arg(name, QString::fromStdString(v.measures)));
    items_.push_back(item);
  }
  expandAll();
  filling_ = false;
}

QTreeWidgetItem* VariablesBrowser::itemOf(int index) const {
  return index >= 0 && index < static_cast<int>(items_.size()) ? items_[index] : nullptr;
}

QTreeWidgetItem* VariablesBrowser::itemNamed(const QString& name) const {
  for (QTreeWidgetItem* item : items_)
    if (item->data(0, Qt::UserRole).toString() == name) return item;
  return nullptr;
}

bool VariablesBrowser::isChecked(int index) const {
  const QTreeWidgetItem* item = itemOf(index);
  return item != nullptr && item->checkState(0) == Qt::Checked;
}

void VariablesBrowser::setChecked(int index, bool checked) {
  if (QTreeWidgetItem* item = itemOf(index))
    item->setCheckState(0, checked ? Qt::Checked : Qt::Unchecked);
}

}  // namespace bondsim::modeller
