#pragma once

#include <QTreeWidget>
#include <vector>

#include "run_variables.h"

namespace bondsim::modeller {

/// The run's variables in a tree, component by component (as OMEdit's variables browser):
/// a component's node holds its sub-components and the variables measured in it, each with a
/// check box and its unit. Checking a variable asks for it in the plot, unchecking takes it out.
class VariablesBrowser : public QTreeWidget {
  Q_OBJECT

 public:
  /// An empty browser.
  explicit VariablesBrowser(QWidget* parent = nullptr);
  /// Shows `variables` (`checked[i]` for variable i; missing entries are unchecked), expanded.
  void setVariables(const std::vector<RunVariable>& variables, const std::vector<bool>& checked);
  /// The item of variable `index` (into the list given), or nullptr.
  QTreeWidgetItem* itemOf(int index) const;
  /// The item of the variable named `name` (an output or channel name), or nullptr.
  QTreeWidgetItem* itemNamed(const QString& name) const;
  /// Whether variable `index` is checked.
  bool isChecked(int index) const;
  /// Checks or unchecks variable `index` (as a click on its box does).
  void setChecked(int index, bool checked);

 Q_SIGNALS:
  /// Variable `index` was checked or unchecked.
  void variableToggled(int index, bool checked);

 private:
  std::vector<QTreeWidgetItem*> items_;  ///< the item of each variable
  bool filling_ = false;                 ///< no signals while the tree is being built
};

}  // namespace bondsim::modeller
