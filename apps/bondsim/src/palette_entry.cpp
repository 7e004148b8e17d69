#include "palette_entry.h"

#include <QPainter>
#include <QPixmap>
#include <QStyleOptionGraphicsItem>

#include "bondsim/bondgraph/library.h"
#include "bondsim/diagram/component_ports.h"
#include "component_factory.h"
#include "component_item.h"

namespace bondsim::modeller {

using bondgraph::ElementKind;

QString kindDescription(ElementKind kind) {
  const char* text = "";
  switch (kind) {
    case ElementKind::SE:
      text = "effort source. e = E(t, parameters, inputs) on port p (out).";
      break;
    case ElementKind::SF:
      text = "flow source. f = F(t, parameters, inputs) on port p (out).";
      break;
    case ElementKind::C:
      text = "capacitor. State q with q' = f, and e = E(q).";
      break;
    case ElementKind::I:
      text = "inertia. State p with p' = e, and f = F(p).";
      break;
    case ElementKind::R:
      text = "resistor. e = E(f), or f = F(e) in the conductance form.";
      break;
    case ElementKind::TF:
      text = "transformer. e1 = m e2 and f2 = m f1.";
      break;
    case ElementKind::GY:
      text = "gyrator. e1 = r f2 and e2 = r f1.";
      break;
    case ElementKind::ZeroJunction:
      text = "zero junction. Every effort is equal, and the signed flows sum to 0.";
      break;
    case ElementKind::OneJunction:
      text = "one junction. Every flow is equal, and the signed efforts sum to 0.";
      break;
    case ElementKind::Word:
      text = "word model. The equations of its own document.";
      break;
    case ElementKind::Input:
      text = "input. y = Y(t, parameters).";
      break;
    case ElementKind::Function:
      text = "function. One equation per output, o = O(inputs, t).";
      break;
    case ElementKind::Integrator:
      text = "integrator. State y with y' = u and y(0) = y0.";
      break;
    case ElementKind::Differentiator:
      text = "differentiator. w = u and y = w'.";
      break;
    case ElementKind::Summator:
      text = "summator. y = sum of s_i u_i.";
      break;
    case ElementKind::Gain:
      text = "gain. y = k u.";
      break;
    case ElementKind::Node:
      text = "node. Every output equals the input.";
      break;
    case ElementKind::XTPlot:
      text = "x-t plot. Each input is recorded against time.";
      break;
    case ElementKind::XYPlot:
      text = "x-y plot. The second input is drawn over the first.";
      break;
    case ElementKind::Ipc:
      text = "pipe block. Inputs go to the 3D viewer; outputs hold its newest reply.";
      break;
  }
  return QString::fromLatin1(bondgraph::kindName(kind).data()) + ": " + QString::fromLatin1(text);
}

QIcon symbolIcon(ElementKind kind) {
  const bondgraph::Component c = makeComponent(kind, "", {0, 0});
  const bondgraph::Library none({});
  ComponentItem item(c, diagram::componentPorts(c, none, ""));
  // the symbol with its stubs, scaled into the icon
  const QRectF body = item.bodyRect().adjusted(-5, -3, 5, 3);
  QPixmap icon(32, 20);
  icon.fill(Qt::transparent);
  QPainter painter(&icon);
  painter.setRenderHint(QPainter::Antialiasing);
  const double scale = std::min(icon.width() / body.width(), icon.height() / body.height());
  painter.translate(icon.width() / 2.0, icon.height() / 2.0);
  painter.scale(scale, scale);
  painter.translate(-body.center());
  QStyleOptionGraphicsItem option;
  item.paint(&painter, &option, nullptr);
  painter.end();
  return QIcon(icon);
}

}  // namespace bondsim::modeller
