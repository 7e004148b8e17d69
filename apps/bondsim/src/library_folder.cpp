#include "library_folder.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace bondsim::modeller {

QString libraryFolderFor(const QString& programDir, const QString& fallback) {
  const QString installed =
      QDir::cleanPath(programDir + "/../" + BONDSIM_DATA_SUBDIR + "/models/library");
  return QFileInfo(installed).isDir() ? installed : fallback;
}

QString defaultLibraryFolder() {
  return libraryFolderFor(QCoreApplication::applicationDirPath(), BONDSIM_LIBRARY_DIR);
}

}  // namespace bondsim::modeller
