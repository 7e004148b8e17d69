#pragma once

#include <QPointF>
#include <QString>

#include "bondsim/bondgraph/model.h"
#include "document_path.h"

namespace bondsim::modeller {

class ModelDocument;

/// Where palette item `key` ("kind:C", "library:<folder>|Name") goes in the document at `path`
/// when the user names no place: the free grid point nearest `wanted` whose footprint keeps
/// 10 units from every component's (diagram::freeSpot); `wanted` when there is no document.
QPointF freeSpotFor(const ModelDocument& doc, const DocumentPath& path, const QString& key,
                    bondgraph::Point wanted);

}  // namespace bondsim::modeller
