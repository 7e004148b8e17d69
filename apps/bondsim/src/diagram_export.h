#pragma once

#include <QList>
#include <QString>

class QGraphicsItem;
class QGraphicsScene;

namespace bondsim::modeller {

class DiagramScene;

/// The margin around an exported diagram, canvas units.
inline constexpr double kExportMargin = 20.0;

/// While it lives, `scene` draws as a picture of it should: no grid dots, nothing selected;
/// both come back when it goes.
class CleanDiagram {
 public:
  /// Hides the grid and the selection of `scene`.
  explicit CleanDiagram(DiagramScene& scene);
  ~CleanDiagram();
  CleanDiagram(const CleanDiagram&) = delete;
  CleanDiagram& operator=(const CleanDiagram&) = delete;

 private:
  DiagramScene& scene_;
  double grid_;
  QList<QGraphicsItem*> selected_;
};

/// Writes the whole diagram of `scene` (no grid, no selection) to `file`, the format chosen by
/// its suffix: .svg (QSvgGenerator, canvas units as px), .pdf (QPdfWriter, vector, one page
/// the diagram's size) or .png (2 px a canvas unit). The file is written atomically. Returns
/// "" on success, else why not, naming the file.
QString exportDiagram(DiagramScene& scene, const QString& file);

}  // namespace bondsim::modeller
