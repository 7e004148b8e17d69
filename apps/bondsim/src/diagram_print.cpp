#include "diagram_print.h"

#include <QPainter>
#include <QPrintDialog>
#include <QPrinter>

#include "diagram_export.h"
#include "diagram_scene.h"

namespace bondsim::modeller {

QString printDiagram(DiagramScene& scene, QPrinter& printer) {
  const QString where = printer.outputFileName().isEmpty()
                            ? QString("printer '%1'").arg(printer.printerName())
                            : printer.outputFileName();
  const QRectF source = scene.itemsBoundingRect().adjusted(-kExportMargin, -kExportMargin,
                                                           kExportMargin, kExportMargin);
  if (scene.items().isEmpty() || source.isEmpty())
    return QString("%1: the diagram is empty").arg(where);
  const CleanDiagram clean(scene);
  QPainter painter;
  if (!painter.begin(&printer)) return QString("%1: cannot print there").arg(where);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setRenderHint(QPainter::TextAntialiasing);
  const QRectF page = printer.pageLayout().paintRectPixels(printer.resolution());
  scene.render(&painter, QRectF(QPointF(0, 0), page.size()), source, Qt::KeepAspectRatio);
  if (!painter.end()) return QString("%1: printing failed").arg(where);
  return {};
}

QString printDiagramWithDialog(DiagramScene& scene, QWidget* parent) {
  QPrinter printer(QPrinter::HighResolution);
  printer.setPageOrientation(scene.itemsBoundingRect().width() > scene.itemsBoundingRect().height()
                                 ? QPageLayout::Landscape
                                 : QPageLayout::Portrait);
  QPrintDialog dialog(&printer, parent);
  dialog.setWindowTitle(QObject::tr("Print diagram"));
  if (dialog.exec() != QDialog::Accepted) return {};
  return printDiagram(scene, printer);
}

}  // namespace bondsim::modeller
