#pragma once

#include <QIcon>
#include <QString>

#include "bondsim/bondgraph/element_kind.h"

namespace bondsim::modeller {

/// What a palette entry's tooltip says: the element's name and its equations, as in
/// docs/elements.md, e.g. "C: capacitor. State q with q' = f, and e = E(q).".
QString kindDescription(bondgraph::ElementKind kind);

/// The palette icon of a kind: its symbol as the canvas draws it (ComponentItem), 32 x 20 px.
QIcon symbolIcon(bondgraph::ElementKind kind);

}  // namespace bondsim::modeller
