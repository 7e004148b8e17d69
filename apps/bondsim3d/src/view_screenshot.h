#pragma once

#include <QImage>
#include <QString>

namespace bondsim::viewer {

class SceneView;

/// what `view` shows now, in device pixels; a null image while the view is hidden
QImage viewImage(SceneView& view);

/// writes what `view` shows as a PNG to `file`, atomically (libs/files); throws
/// files::FileError naming `file`, also when the view is hidden (nothing drawn to save)
void saveViewScreenshot(SceneView& view, const QString& file);

}  // namespace bondsim::viewer
