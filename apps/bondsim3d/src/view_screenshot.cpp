#include "view_screenshot.h"

#include <QBuffer>
#include <QByteArray>
#include <string_view>

#include "bondsim/files/atomic_file.h"
#include "bondsim/files/file_error.h"
#include "bondsim/ui/vtk_widget.h"
#include "scene_view.h"

namespace bondsim::viewer {

QImage viewImage(SceneView& view) {
  if (!view.isVisible()) return {};
  return view.vtkWidget()->grabFramebuffer();
}

void saveViewScreenshot(SceneView& view, const QString& file) {
  const QImage image = viewImage(view);
  if (image.isNull()) {
    throw files::FileError(file.toStdString(), "the 3D view is not shown, so there is no picture");
  }
  QByteArray png;
  QBuffer buffer(&png);
  buffer.open(QIODevice::WriteOnly);
  if (!image.convertToFormat(QImage::Format_RGB888).save(&buffer, "PNG")) {
    throw files::FileError(file.toStdString(), "the picture could not be encoded as PNG");
  }
  files::writeFileAtomically(file.toStdString(),
                             std::string_view(png.constData(), static_cast<size_t>(png.size())));
}

}  // namespace bondsim::viewer
