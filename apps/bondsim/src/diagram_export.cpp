#include "diagram_export.h"

#include <QBuffer>
#include <QFileInfo>
#include <QGraphicsItem>
#include <QImage>
#include <QPainter>
#include <QPalette>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <exception>
#include <optional>

#include "bondsim/files/atomic_file.h"
#include "diagram_scene.h"

namespace bondsim::modeller {

namespace {

// renders the scene's items into `device`, `target` being its drawing area
void render(QGraphicsScene& scene, QPaintDevice& device, const QRectF& source,
            const QRectF& target) {
  QPainter painter(&device);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setRenderHint(QPainter::TextAntialiasing);
  scene.render(&painter, target, source, Qt::KeepAspectRatio);
}

}  // namespace

CleanDiagram::CleanDiagram(DiagramScene& scene)
    : scene_(scene), grid_(scene.grid()), selected_(scene.selectedItems()) {
  scene.clearSelection();
  scene.setGrid(0);
}

CleanDiagram::~CleanDiagram() {
  scene_.setGrid(grid_);
  for (QGraphicsItem* item : selected_) item->setSelected(true);
}

QString exportDiagram(DiagramScene& scene, const QString& file) {
  const QString suffix = QFileInfo(file).suffix().toLower();
  if (suffix != "svg" && suffix != "pdf" && suffix != "png")
    return QString("%1: the diagram is exported as .svg, .pdf or .png").arg(file);
  const QRectF source = scene.itemsBoundingRect().adjusted(-kExportMargin, -kExportMargin,
                                                           kExportMargin, kExportMargin);
  if (source.isEmpty()) return QString("%1: the diagram is empty").arg(file);
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  QString problem;
  std::optional<CleanDiagram> clean(scene);
  if (suffix == "svg") {
    QSvgGenerator svg;
    svg.setOutputDevice(&buffer);
    svg.setSize(source.size().toSize());
    svg.setViewBox(QRectF(QPointF(0, 0), source.size()));
    svg.setTitle(QFileInfo(file).completeBaseName());
    svg.setDescription("a BondSim diagram");
    render(scene, svg, source, QRectF(QPointF(0, 0), source.size()));
  } else if (suffix == "pdf") {
    QPdfWriter pdf(&buffer);
    pdf.setResolution(72);  // a canvas unit is a point
    pdf.setPageSize(QPageSize(source.size(), QPageSize::Point));
    pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
    pdf.setTitle(QFileInfo(file).completeBaseName());
    render(scene, pdf, source, QRectF(QPointF(0, 0), source.size()));
  } else {
    QImage image((source.size() * 2).toSize(), QImage::Format_ARGB32_Premultiplied);
    image.fill(scene.palette().color(QPalette::Base));
    render(scene, image, source, QRectF(QPointF(0, 0), source.size() * 2));
    if (!image.save(&buffer, "PNG")) problem = QString("%1: could not encode the PNG").arg(file);
  }
  clean.reset();
  if (!problem.isEmpty()) return problem;
  if (bytes.isEmpty()) return QString("%1: nothing was drawn").arg(file);
  try {
    files::writeFileAtomically(
        file.toStdString(),
        std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

}  // namespace bondsim::modeller
