#include "bondsim/ui/recent_files.h"

#include <QAction>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace bondsim::ui {

RecentFiles::RecentFiles(QString key, int limit) : key_(std::move(key)), limit_(limit) {}

void RecentFiles::remember(const QString& path) const {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  QSettings settings;
  QStringList recent = settings.value(key_).toStringList();
  recent.removeAll(absolute);
  recent.prepend(absolute);
  while (recent.size() > limit_) recent.removeLast();
  settings.setValue(key_, recent);
}

QStringList RecentFiles::files() const {
  return QSettings().value(key_).toStringList();
}

void RecentFiles::fill(QMenu* menu, const std::function<void(const QString&)>& open) const {
  menu->clear();
  const QStringList recent = files();
  if (recent.isEmpty()) menu->addAction(QMenu::tr("(none)"))->setEnabled(false);
  for (const QString& path : recent) menu->addAction(path, menu, [open, path] { open(path); });
}

}  // namespace bondsim::ui
