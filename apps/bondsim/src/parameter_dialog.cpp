#include "parameter_dialog.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QVBoxLayout>

#include "bondsim/expr/parser.h"

namespace bondsim::modeller {

using bondgraph::ElementKind;

QString expressionError(const QString& text) {
  try {
    (void)expr::parse(text.toStdString());
    return {};
  } catch (const expr::ParseError& e) {
    return QString("column %1: %2").arg(e.column()).arg(QString::fromStdString(e.reason()));
  }
}

ParameterDialog::ParameterDialog(const bondgraph::Component& c, QWidget* parent)
    : QDialog(parent),
      error_(new QLabel),
      buttons_(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel)) {
  setWindowTitle(tr("Parameters of %1").arg(QString::fromStdString(c.name)));
  auto* layout = new QVBoxLayout(this);
  auto* props = new QGroupBox(tr("Properties"));
  auto* form = new QFormLayout(props);
  // the kind's property names; a function has one per signal output
  std::vector<std::string> names = bondgraph::propertyNames(c.kind);
  if (c.kind == ElementKind::Function) {
    names.clear();
    for (const auto& p : c.ports)
      if (p.spec.kind == bondgraph::PortKind::SignalOut) names.push_back(p.spec.name);
  }
  for (const auto& n : names) {
    const std::string* value = c.property(n);
    auto* edit = new QLineEdit(value != nullptr ? QString::fromStdString(*value) : QString());
    edit->setObjectName(QString::fromStdString("property_" + n));
    if (n == "rtol" || n == "atol") edit->setPlaceholderText(tr("the run's (optional)"));
    form->addRow(QString::fromStdString(n), edit);
    properties_.push_back({QString::fromStdString(n), edit, !bondgraph::isTextProperty(n)});
    connect(edit, &QLineEdit::textChanged, this, &ParameterDialog::validate);
  }
  if (!names.empty())
    layout->addWidget(props);
  else
    delete props;
  // start guesses of the algebraic unknowns (Newton's first guess at the start time)
  std::vector<std::string> starts = bondgraph::startPropertyNames(c.kind);
  if (c.kind == ElementKind::Function) {
    for (const auto& n : names) starts.push_back(n + "_start");
  }
  if (!starts.empty()) {
    auto* box = new QGroupBox(tr("Start guesses (algebraic unknowns, optional)"));
    auto* startForm = new QFormLayout(box);
    for (const auto& n : starts) {
      const std::string* value = c.property(n);
      auto* edit = new QLineEdit(value != nullptr ? QString::fromStdString(*value) : QString());
      edit->setObjectName(QString::fromStdString("property_" + n));
      edit->setPlaceholderText(tr("0"));
      startForm->addRow(QString::fromStdString(n), edit);
      properties_.push_back({QString::fromStdString(n), edit, true});
      connect(edit, &QLineEdit::textChanged, this, &ParameterDialog::validate);
    }
    layout->addWidget(box);
  }
  auto* params = new QGroupBox(tr("Parameters (name, value, units)"));
  parameterForm_ = new QFormLayout(params);
  for (const auto& p : c.parameters) addParameterRow(p);
  auto* add = new QPushButton(tr("Add parameter"));
  connect(add, &QPushButton::clicked, this, [this] { addParameterRow(); });
  layout->addWidget(params);
  layout->addWidget(add);
  error_->setStyleSheet("color: #b00000");
  error_->setObjectName("errorLabel");
  error_->setWordWrap(true);
  layout->addWidget(error_);
  layout->addWidget(buttons_);
  connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
  validate();
}

std::vector<QLineEdit*> ParameterDialog::addParameterRow(const bondgraph::Parameter& p) {
  std::vector<QLineEdit*> row{new QLineEdit(QString::fromStdString(p.name)),
                              new QLineEdit(QString::fromStdString(p.value)),
                              new QLineEdit(QString::fromStdString(p.units))};
  row[0]->setPlaceholderText(tr("name"));
  row[1]->setPlaceholderText(tr("value"));
  row[2]->setPlaceholderText(tr("units"));
  auto* line = new QHBoxLayout;
  for (auto* e : row) {
    line->addWidget(e);
    connect(e, &QLineEdit::textChanged, this, &ParameterDialog::validate);
  }
  parameterForm_->addRow(line);
  parameters_.push_back(row);
  validate();
  return row;
}

QLineEdit* ParameterDialog::propertyEdit(const QString& name) const {
  for (const auto& f : properties_)
    if (f.name == name) return f.edit;
  return nullptr;
}

QString ParameterDialog::errorText() const {
  return error_->text();
}

void ParameterDialog::validate() {
  QString first;
  const auto check = [&first](QLineEdit* edit, const QString& label) {
    const QString err =
        edit->text().trimmed().isEmpty() ? QString() : expressionError(edit->text());
    edit->setStyleSheet(err.isEmpty() ? QString() : "background: #ffe0e0");
    if (!err.isEmpty() && first.isEmpty()) first = label + ": " + err;
  };
  for (const auto& f : properties_)
    if (f.expression) check(f.edit, f.name);
  for (const auto& row : parameters_) {
    check(row[1], row[0]->text().isEmpty() ? tr("parameter") : row[0]->text());
    const QString name = row[0]->text();
    if (!name.isEmpty() && expressionError(name).isEmpty() &&
        name.contains(QRegularExpression("\\W")))
      first = first.isEmpty() ? tr("'%1' is not a name").arg(name) : first;
  }
  error_->setText(first);
  buttons_->button(QDialogButtonBox::Ok)->setEnabled(first.isEmpty());
}

std::vector<bondgraph::Property> ParameterDialog::properties() const {
  std::vector<bondgraph::Property> out;
  for (const auto& f : properties_)
    if (!f.edit->text().trimmed().isEmpty())
      out.push_back({f.name.toStdString(), f.edit->text().trimmed().toStdString()});
  return out;
}

std::vector<bondgraph::Parameter> ParameterDialog::parameters() const {
  std::vector<bondgraph::Parameter> out;
  for (const auto& row : parameters_) {
    if (row[0]->text().trimmed().isEmpty()) continue;
    bondgraph::Parameter p;
    p.name = row[0]->text().trimmed().toStdString();
    p.value = row[1]->text().trimmed().toStdString();
    p.units = row[2]->text().trimmed().toStdString();
    out.push_back(p);
  }
  return out;
}

}  // namespace bondsim::modeller
