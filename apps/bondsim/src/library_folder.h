#pragma once

#include <QString>

namespace bondsim::modeller {

/// The model library of an installation whose programs live in `programDir`:
/// `programDir/../share/bondsim/models/library` when that folder exists, else `fallback`.
QString libraryFolderFor(const QString& programDir, const QString& fallback);

/// The palette's library when no --library is given: the installed
/// share/bondsim/models/library next to the running program's bin/, else the source
/// tree's models/library (a program run from its build folder). Needs a QCoreApplication.
QString defaultLibraryFolder();

}  // namespace bondsim::modeller
