#include "diagram_scene.h"

#include <QGraphicsLineItem>
#include <QGraphicsSceneMouseEvent>
#include <QGraphicsView>
#include <QPainter>
#include <QTimer>
#include <algorithm>
#include <cmath>

#include "causal_strokes.h"
#include "component_item.h"
#include "connection_item.h"
#include "diagram_colours.h"
#include "diagram_geometry.h"
#include "document_port_item.h"
#include "model_document.h"
#include "power_legend.h"

namespace bondsim::modeller {

namespace {

// the outward direction of the boundary side nearest to a document port (its stored side
// when the port lies inside, away from the boundary)
bondgraph::Point boundarySide(const QRectF& frame, const bondgraph::DocumentPort& port) {
  const double x = port.position.x, y = port.position.y;
  const double d[4] = {std::abs(x - frame.left()), std::abs(frame.right() - x),
                       std::abs(y - frame.top()), std::abs(frame.bottom() - y)};
  const bondgraph::Point out[4] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
  const int best = static_cast<int>(std::min_element(d, d + 4) - d);
  return d[best] < 2.0 ? out[best] : documentPortOutward(port);
}

}  // namespace

DiagramScene::DiagramScene(ModelDocument* doc, DocumentPath path, QObject* parent)
    : QGraphicsScene(parent), doc_(doc), path_(std::move(path)) {
  // a Build's strokes hold for the model that was built: an edit hides them
  connect(doc_, &ModelDocument::changed, this, [this] {
    causality_.clear();
    powerFlow_ = {};
  });
  connect(doc_, &ModelDocument::changed, this, &DiagramScene::scheduleRebuild);
  rebuild();
}

void DiagramScene::setCausality(std::vector<dae::PortCausality> causality) {
  causality_ = std::move(causality);
  rebuild();
}

void DiagramScene::setPowerFlow(PowerFlow flow) {
  powerFlow_ = std::move(flow);
  rebuild();
}

void DiagramScene::setPath(DocumentPath path) {
  path_ = std::move(path);
  clearSelection();
  rebuild();
}

void DiagramScene::scheduleRebuild() {
  // items may be inside their own event handlers: rebuild once control is back in the loop
  if (rebuildPending_) return;
  rebuildPending_ = true;
  QTimer::singleShot(0, this, [this] {
    if (rebuildPending_) rebuild();
  });
}

void DiagramScene::rebuild() {
  rebuildPending_ = false;
  const Selection keep = selection();
  rubberLine_ = nullptr;
  dragFrom_.reset();
  clear();
  const bondgraph::Document* d = doc_->document(path_);
  if (d == nullptr) return;
  // the boundary of a component's document hugs its items (an empty one is 600 x 400)
  QRectF frame;
  for (const auto& c : d->components) {
    auto* item = new ComponentItem(c, doc_->portsOf(c));
    addItem(item);
    item->setSelected(std::find(keep.components.begin(), keep.components.end(), c.name) !=
                      keep.components.end());
    frame |= item->sceneBoundingRect().adjusted(-30, -30, 30, 30);
  }
  if (!path_.empty()) {
    // the document's boundary, with its ports on it
    for (const auto& p : d->ports) frame |= QRectF(p.position.x - 1, p.position.y - 1, 2, 2);
    if (frame.isNull()) frame = QRectF(0, 0, 600, 400);
    auto* boundary = addRect(frame, QPen(diagramColours(palette()).boundary, 2));
    boundary->setZValue(-1);
    auto* title = addSimpleText(QString::fromStdString(path_.back()));
    QFont f = title->font();
    f.setBold(true);
    title->setFont(f);
    title->setBrush(diagramColours(palette()).ink);
    title->setPos(frame.left() + 6, frame.top() - 22);
    for (const auto& p : d->ports) addItem(new DocumentPortItem(p, boundarySide(frame, p)));
  }
  const auto onEdit = [this](ConnectionRef ref, std::vector<bondgraph::Point> route) {
    if (auto reason = setRoute(*doc_, path_, ref, route))
      Q_EMIT statusMessage(QString::fromStdString(*reason));
  };
  const std::vector<CausalStroke> strokes = causalStrokes(causality_, *d, path_);
  const std::vector<double> power =
      powerFlow_.empty() ? std::vector<double>{} : documentBondPower(powerFlow_, *d, path_);
  const double topPower = largestBondPower(powerFlow_);
  for (bool signal : {false, true}) {
    const auto& list = signal ? d->signals : d->bonds;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const auto a = portPosition(list[i].from), b = portPosition(list[i].to);
      if (!a || !b) continue;
      std::vector<QPointF> pts{*a};
      for (const auto& p : list[i].route) pts.emplace_back(p.x, p.y);
      pts.push_back(*b);
      const ConnectionRef ref{signal, static_cast<int>(i)};
      auto* item = new ConnectionItem(ref, pts, onEdit);
      if (!signal && i < strokes.size())
        item->setCausalStroke(strokes[i].end, strokes[i].derivative);
      if (!signal && i < power.size() && power[i] >= 0.0)
        item->setPowerColour(powerColour(diagramColours(palette()), power[i], topPower));
      addItem(item);
      item->setSelected(std::find(keep.connections.begin(), keep.connections.end(), ref) !=
                        keep.connections.end());
    }
  }
  if (frame.isNull()) frame = QRectF(0, 0, 600, 400);
  if (!powerFlow_.empty()) {
    // the Power Flow legend under the diagram
    auto* legend = new PowerLegend(topPower, powerFlow_.duration);
    legend->setPos(frame.left(), frame.bottom() + 20);
    addItem(legend);
    frame |= legend->sceneBoundingRect();
  }
  setSceneRect(frame.adjusted(-200, -200, 200, 200));
}

Selection DiagramScene::selection() const {
  Selection s;
  for (QGraphicsItem* item : selectedItems()) {
    if (auto* c = dynamic_cast<ComponentItem*>(item)) s.components.push_back(c->name());
    if (auto* c = dynamic_cast<ConnectionItem*>(item)) s.connections.push_back(c->ref());
  }
  return s;
}

std::vector<std::string> DiagramScene::selectedComponents() const {
  return selection().components;
}

ComponentItem* DiagramScene::componentItem(const std::string& name) const {
  for (QGraphicsItem* item : items())
    if (auto* c = dynamic_cast<ComponentItem*>(item); c != nullptr && c->name() == name) return c;
  return nullptr;
}

bool DiagramScene::selectComponent(const std::string& component, const std::string& port) {
  clearSelection();
  ComponentItem* item = componentItem(component);
  if (item == nullptr) return false;
  item->setSelected(true);
  item->highlightPort(port);
  for (QGraphicsView* v : views()) v->ensureVisible(item);
  return true;
}

std::optional<QPointF> DiagramScene::portPosition(const bondgraph::EndPoint& end) const {
  if (end.component.empty()) {
    for (QGraphicsItem* item : items())
      if (auto* p = dynamic_cast<DocumentPortItem*>(item); p != nullptr && p->name() == end.port)
        return p->anchor();
    return std::nullopt;
  }
  if (ComponentItem* c = componentItem(end.component)) return c->portPosition(end.port);
  return std::nullopt;
}

std::optional<bondgraph::EndPoint> DiagramScene::endPointAt(QPointF scenePos) const {
  for (QGraphicsItem* item : items(QRectF(scenePos - QPointF(14, 14), QSizeF(28, 28)))) {
    if (auto* c = dynamic_cast<ComponentItem*>(item)) {
      if (auto port = c->portAt(scenePos)) return bondgraph::EndPoint{c->name(), *port, -1};
    }
    if (auto* p = dynamic_cast<DocumentPortItem*>(item)) {
      const QPointF d = p->anchor() - scenePos;
      if (std::hypot(d.x(), d.y()) < 12) return bondgraph::EndPoint{"", p->name(), -1};
    }
  }
  return std::nullopt;
}

EditResult DiagramScene::dragConnection(const bondgraph::EndPoint& from,
                                        const bondgraph::EndPoint& to) {
  auto reason = connectPorts(*doc_, path_, from, to);
  if (reason)
    Q_EMIT statusMessage(tr("Connection refused: %1").arg(QString::fromStdString(*reason)));
  return reason;
}

void DiagramScene::mousePressEvent(QGraphicsSceneMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    if (auto end = endPointAt(event->scenePos())) {
      dragFrom_ = end;
      rubberLine_ = addLine(QLineF(event->scenePos(), event->scenePos()),
                            QPen(diagramColours(palette()).selected, 1.5, Qt::DotLine));
      event->accept();
      return;
    }
  }
  QGraphicsScene::mousePressEvent(event);
}

void DiagramScene::mouseMoveEvent(QGraphicsSceneMouseEvent* event) {
  if (dragFrom_ && rubberLine_ != nullptr) {
    rubberLine_->setLine(QLineF(rubberLine_->line().p1(), event->scenePos()));
    return;
  }
  QGraphicsScene::mouseMoveEvent(event);
}

void DiagramScene::mouseReleaseEvent(QGraphicsSceneMouseEvent* event) {
  if (dragFrom_) {
    const bondgraph::EndPoint from = *dragFrom_;
    dragFrom_.reset();
    delete rubberLine_;
    rubberLine_ = nullptr;
    if (auto to = endPointAt(event->scenePos()); to && !(*to == from)) dragConnection(from, *to);
    return;
  }
  QGraphicsScene::mouseReleaseEvent(event);
  finishMove();
}

void DiagramScene::finishMove() {
  std::vector<std::pair<std::string, bondgraph::Point>> moves;
  for (QGraphicsItem* item : items()) {
    auto* c = dynamic_cast<ComponentItem*>(item);
    if (c == nullptr || c->pos() == c->placedAt()) continue;
    const bondgraph::Point p = snapToGrid({c->pos().x(), c->pos().y()}, grid_);
    moves.emplace_back(c->name(), p);
  }
  if (moves.empty()) return;
  if (auto reason = moveComponents(*doc_, path_, moves)) {
    Q_EMIT statusMessage(QString::fromStdString(*reason));
    rebuild();
  }
}

void DiagramScene::mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) {
  for (QGraphicsItem* item : items(event->scenePos())) {
    if (auto* c = dynamic_cast<ComponentItem*>(item)) {
      Q_EMIT componentActivated(QString::fromStdString(c->name()));
      return;
    }
  }
  QGraphicsScene::mouseDoubleClickEvent(event);
}

bool DiagramScene::event(QEvent* event) {
  const bool done = QGraphicsScene::event(event);
  if (event->type() == QEvent::PaletteChange) rebuild();
  return done;
}

void DiagramScene::drawBackground(QPainter* painter, const QRectF& rect) {
  const DiagramColours colours = diagramColours(palette());
  painter->fillRect(rect, colours.background);
  if (grid_ <= 0) return;
  painter->setPen(QPen(colours.grid, 0));
  const double g = grid_ * 2;
  for (double x = std::floor(rect.left() / g) * g; x < rect.right(); x += g)
    for (double y = std::floor(rect.top() / g) * g; y < rect.bottom(); y += g)
      painter->drawPoint(QPointF(x, y));
}

}  // namespace bondsim::modeller
