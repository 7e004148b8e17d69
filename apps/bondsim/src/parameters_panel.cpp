#include "parameters_panel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "viewer_messages.h"

namespace bondsim::modeller {

namespace {

constexpr int kSteps = 1000;  // slider positions over the range

// a number as typed, '.' as the decimal point whatever the locale (QString::toDouble)
bool readNumber(const QLineEdit* field, double& value) {
  bool ok = false;
  value = field->text().trimmed().toDouble(&ok);
  return ok && std::isfinite(value);
}

QString text(double v) {
  return QString::fromStdString(shortNumber(v));
}

}  // namespace

ParametersPanel::ParametersPanel(QWidget* parent)
    : QWidget(parent), picker_(new QComboBox), list_(new QVBoxLayout), status_(new QLabel) {
  auto* layout = new QVBoxLayout(this);
  auto* top = new QHBoxLayout;
  picker_->setObjectName("parameterPicker");
  picker_->setEditable(true);
  picker_->setInsertPolicy(QComboBox::NoInsert);
  picker_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  auto* add = new QPushButton(tr("Add"));
  add->setObjectName("addParameter");
  top->addWidget(picker_, 1);
  top->addWidget(add);
  layout->addLayout(top);
  layout->addLayout(list_);
  status_->setWordWrap(true);
  layout->addWidget(status_);
  layout->addStretch(1);
  connect(add, &QPushButton::clicked, this, [this] { pick(picker_->currentText().trimmed()); });
  updateStatus();
}

void ParametersPanel::setAvailable(const std::vector<dae::ParameterValue>& parameters) {
  available_ = parameters;
  const QString typed = picker_->currentText();
  picker_->clear();
  for (const auto& p : parameters) picker_->addItem(QString::fromStdString(p.name));
  picker_->setEditText(typed);
  for (auto it = rows_.begin(); it != rows_.end();) {
    const std::string name = (*it)->name.toStdString();
    const auto known = std::find_if(parameters.begin(), parameters.end(),
                                    [&](const dae::ParameterValue& p) { return p.name == name; });
    if (known != parameters.end()) {
      (*it)->model = known->value;  // the model's value may have been edited
      ++it;
      continue;
    }
    delete (*it)->box;
    it = rows_.erase(it);
  }
  updateStatus();
}

bool ParametersPanel::pick(const QString& name) {
  const auto p = std::find_if(available_.begin(), available_.end(),
                              [&](const auto& a) { return a.name == name.toStdString(); });
  if (p == available_.end() || find(name) != nullptr) return false;
  auto row = std::make_unique<Row>();
  row->name = name;
  row->model = p->value;
  row->current = p->value;
  row->box = new QWidget;
  row->box->setObjectName("parameter:" + name);
  auto* grid = new QVBoxLayout(row->box);
  grid->setContentsMargins(0, 4, 0, 4);
  auto* head = new QHBoxLayout;
  auto* label =
      new QLabel(p->units.empty() ? name : name + " [" + QString::fromStdString(p->units) + "]");
  row->value = new QLineEdit(text(p->value));
  row->value->setObjectName("value");
  row->value->setMaximumWidth(110);
  head->addWidget(label, 1);
  head->addWidget(row->value);
  auto* range = new QHBoxLayout;
  const double v = p->value;
  const double low = v > 0 ? 0.0 : (v < 0 ? 2 * v : -1.0), high = v > 0 ? 2 * v : (v < 0 ? 0 : 1);
  row->min = new QLineEdit(text(low));
  row->max = new QLineEdit(text(high));
  row->min->setObjectName("min");
  row->max->setObjectName("max");
  row->slider = new QSlider(Qt::Horizontal);
  row->slider->setRange(0, kSteps);
  for (QLineEdit* e : {row->min, row->max}) e->setMaximumWidth(70);
  range->addWidget(row->min);
  range->addWidget(row->slider, 1);
  range->addWidget(row->max);
  grid->addLayout(head);
  grid->addLayout(range);
  list_->addWidget(row->box);
  Row* r = row.get();
  rows_.push_back(std::move(row));
  showValue(*r);
  // every change is one explicit action: a released slider, Enter in the value field
  connect(r->slider, &QSlider::sliderReleased, this, [this, r] {
    double a = 0, b = 0;
    if (!readNumber(r->min, a) || !readNumber(r->max, b)) return;
    commit(*r, a + (b - a) * r->slider->value() / kSteps);
  });
  connect(r->slider, &QSlider::actionTriggered, this, [this, r](int action) {
    // keyboard and page steps (not a drag, which ends in sliderReleased)
    if (action == QAbstractSlider::SliderMove || r->slider->isSliderDown()) return;
    QMetaObject::invokeMethod(
        this,
        [this, r] {
          double a = 0, b = 0;
          if (readNumber(r->min, a) && readNumber(r->max, b))
            commit(*r, a + (b - a) * r->slider->value() / kSteps);
        },
        Qt::QueuedConnection);
  });
  connect(r->value, &QLineEdit::returnPressed, this, [this, r] {
    double value = 0;
    if (readNumber(r->value, value)) commit(*r, value);
  });
  for (QLineEdit* e : {r->min, r->max})
    connect(e, &QLineEdit::editingFinished, this, [this, r] { showValue(*r); });
  updateStatus();
  return true;
}

std::vector<std::string> ParametersPanel::liveNames() const {
  std::vector<std::string> names;
  for (const auto& r : rows_) names.push_back(r->name.toStdString());
  return names;
}

std::vector<std::pair<QString, double>> ParametersPanel::changedValues() const {
  std::vector<std::pair<QString, double>> changed;
  for (const auto& r : rows_) {
    if (r->current != r->model) changed.emplace_back(r->name, r->current);
  }
  return changed;
}

void ParametersPanel::setRunning(bool running, const std::vector<std::string>& live) {
  running_ = running;
  runLive_ = running ? live : std::vector<std::string>{};
  updateStatus();
}

bool ParametersPanel::setValue(const QString& name, double value) {
  Row* r = find(name);
  double a = 0, b = 0;
  if (r == nullptr || !readNumber(r->min, a) || !readNumber(r->max, b)) return false;
  if (value < std::min(a, b) || value > std::max(a, b)) return false;
  r->value->setText(text(value));
  commit(*r, value);
  return true;
}

void ParametersPanel::showRunValue(const QString& name, double value, double time) {
  Row* r = find(name);
  if (r == nullptr) return;
  r->current = value;
  r->value->setToolTip(tr("%1 since t = %2 s of the run").arg(text(value), text(time)));
  showValue(*r);
}

void ParametersPanel::commit(Row& row, double value) {
  row.current = value;
  showValue(row);
  const std::string name = row.name.toStdString();
  if (running_ && std::find(runLive_.begin(), runLive_.end(), name) != runLive_.end())
    Q_EMIT changeRequested(row.name, value);
  updateStatus();
}

void ParametersPanel::showValue(Row& row) {
  row.value->setText(text(row.current));
  double a = 0, b = 0;
  if (!readNumber(row.min, a) || !readNumber(row.max, b) || a == b) return;
  const double at = std::clamp((row.current - a) / (b - a), 0.0, 1.0);
  const QSignalBlocker quiet(row.slider);
  row.slider->setValue(static_cast<int>(std::lround(at * kSteps)));
}

void ParametersPanel::updateStatus() {
  if (available_.empty()) {
    status_->setText(tr("Build the model (Ctrl+B) to list its parameters."));
  } else if (rows_.empty()) {
    status_->setText(tr("Pick a parameter to tune it during a run."));
  } else if (!running_) {
    status_->setText(
        tr("The next run makes these live, from the values shown: a change during the run "
           "applies at the next output time. The model file is not changed."));
  } else {
    QStringList waiting;
    for (const auto& r : rows_) {
      if (std::find(runLive_.begin(), runLive_.end(), r->name.toStdString()) == runLive_.end())
        waiting << r->name;
    }
    status_->setText(
        waiting.isEmpty()
            ? tr("Running: a change applies at the next output time.")
            : tr("Running: %1 will be live from the next run.").arg(waiting.join(", ")));
  }
}

ParametersPanel::Row* ParametersPanel::find(const QString& name) {
  for (auto& r : rows_) {
    if (r->name == name) return r.get();
  }
  return nullptr;
}

const ParametersPanel::Row* ParametersPanel::find(const QString& name) const {
  for (const auto& r : rows_) {
    if (r->name == name) return r.get();
  }
  return nullptr;
}

QSlider* ParametersPanel::slider(const QString& name) const {
  const Row* r = find(name);
  return r == nullptr ? nullptr : r->slider;
}

QLineEdit* ParametersPanel::valueField(const QString& name) const {
  const Row* r = find(name);
  return r == nullptr ? nullptr : r->value;
}

std::pair<QLineEdit*, QLineEdit*> ParametersPanel::rangeFields(const QString& name) const {
  const Row* r = find(name);
  return r == nullptr ? std::pair<QLineEdit*, QLineEdit*>{} : std::pair{r->min, r->max};
}

QString ParametersPanel::status() const {
  return status_->text();
}

}  // namespace bondsim::modeller
