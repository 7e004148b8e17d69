#pragma once

#include <QString>
#include <QStringList>
#include <functional>

class QMenu;

namespace bondsim::ui {

/// The files an application opened or saved lately, newest first, each once, kept in its
/// QSettings under `key` (File > Recent Files of both apps).
class RecentFiles {
 public:
  /// The list under `key`, at most `limit` long.
  explicit RecentFiles(QString key = "recentFiles", int limit = 8);
  /// Puts `path` (made absolute) first, dropping an older entry of it and the oldest past the
  /// limit.
  void remember(const QString& path) const;
  /// The files, newest first.
  QStringList files() const;
  /// Refills `menu`: one action per file that calls `open` with its path, or a disabled
  /// "(none)" when the list is empty.
  void fill(QMenu* menu, const std::function<void(const QString&)>& open) const;

 private:
  QString key_;
  int limit_;
};

}  // namespace bondsim::ui
