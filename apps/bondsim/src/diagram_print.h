#pragma once

#include <QString>

class QPrinter;
class QWidget;

namespace bondsim::modeller {

class DiagramScene;

/// Prints the whole diagram of `scene` (no grid, no selection) on one page of `printer`, as
/// large as the page allows with its aspect kept. Returns "" on success, else why not (naming
/// the output file when the printer writes one).
QString printDiagram(DiagramScene& scene, QPrinter& printer);

/// File > Print: asks for a printer with QPrintDialog and prints the diagram there; "" when
/// printed or cancelled, else why not.
QString printDiagramWithDialog(DiagramScene& scene, QWidget* parent);

}  // namespace bondsim::modeller
