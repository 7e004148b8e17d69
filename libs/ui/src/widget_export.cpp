#include "bondsim/ui/widget_export.h"

#include <QBuffer>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <QWidget>
#include <stdexcept>

#include "bondsim/files/atomic_file.h"

namespace bondsim::ui {

namespace {

// draws the widget into `device`, then writes the bytes to `file` in one step
void renderAndWrite(QWidget& widget, QPaintDevice& device, const QByteArray& bytes,
                    const QString& what, const QString& file) {
  QPainter painter;
  if (!painter.begin(&device))
    throw std::runtime_error("cannot draw the " + what.toStdString() + " '" + file.toStdString() +
                             "'");
  widget.render(&painter, {}, {}, QWidget::DrawChildren);
  painter.end();
  if (bytes.isEmpty())
    throw std::runtime_error("nothing was drawn into the " + what.toStdString() + " '" +
                             file.toStdString() + "'");
  // writeFileAtomically throws a message naming the file
  files::writeFileAtomically(
      file.toStdString(),
      std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
}

}  // namespace

void writeWidgetSvg(QWidget& widget, const QString& file, const QString& title) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  QSvgGenerator svg;
  svg.setOutputDevice(&buffer);
  svg.setSize(widget.size());
  svg.setViewBox(QRect(QPoint(0, 0), widget.size()));
  svg.setTitle(title);
  svg.setResolution(96);
  renderAndWrite(widget, svg, bytes, "SVG picture", file);
}

void writeWidgetPdf(QWidget& widget, const QString& file, const QString& title) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  {
    QPdfWriter pdf(&buffer);
    pdf.setTitle(title);
    pdf.setCreator("BondSim");
    pdf.setResolution(96);
    // the page is the widget: its size in points (1/72 inch) at 96 px per inch
    pdf.setPageSize(QPageSize(QSizeF(widget.width() * 0.75, widget.height() * 0.75),
                              QPageSize::Point, title, QPageSize::ExactMatch));
    pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
    QPainter painter;
    if (!painter.begin(&pdf))
      throw std::runtime_error("cannot draw the PDF document '" + file.toStdString() + "'");
    widget.render(&painter, {}, {}, QWidget::DrawChildren);
    painter.end();
  }
  if (bytes.isEmpty())
    throw std::runtime_error("nothing was drawn into the PDF document '" + file.toStdString() +
                             "'");
  files::writeFileAtomically(
      file.toStdString(),
      std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
}

}  // namespace bondsim::ui
