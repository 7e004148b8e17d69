// the File menu of the main window: new models, open, save, recent files
#include <QFileDialog>
#include <QFileInfo>
#include <QMdiArea>
#include <QMdiSubWindow>
#include <QMenuBar>
#include <QMessageBox>
#include <QProcessEnvironment>
#include <QSettings>
#include <QStatusBar>

#include "bondsim/ui/recent_files.h"
#include "main_window.h"
#include "urdf_import_command.h"

namespace bondsim::viewer {

namespace {
constexpr int kMaxRecent = 8;
const char* const kRecentKey = "recentFiles";
}  // namespace

void MainWindow::createFileMenu() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QMenu* fresh = file->addMenu(tr("&New"));
  fresh->addAction(tr("&Robot"), this, [this] { newDocument(ModelKind::Robot); });
  fresh->addAction(tr("&Tool"), this, [this] { newDocument(ModelKind::Tool); });
  fresh->addAction(tr("&Object"), this, [this] { newDocument(ModelKind::Object); });
  fresh->addAction(tr("&Project"), this, [this] { newDocument(ModelKind::Project); })
      ->setShortcut(QKeySequence::New);
  file->addAction(tr("Open &Project..."), this, [this] { openWithDialog("Projects"); });
  file->addAction(tr("&Open..."), this, [this] { openWithDialog(QString()); })
      ->setShortcut(QKeySequence::Open);
  recentMenu_ = file->addMenu(tr("Recent &Files"));
  connect(recentMenu_, &QMenu::aboutToShow, this, &MainWindow::fillRecentMenu);
  file->addAction(tr("Open &Sample Scene"), this, &MainWindow::openSample);
  file->addAction(tr("Import &URDF..."), this, &MainWindow::importUrdfWithDialog);
  file->addSeparator();
  file->addAction(tr("&Save"), this, [this] { saveWithDialog(false); })
      ->setShortcut(QKeySequence::Save);
  file->addAction(tr("Save &As..."), this, [this] { saveWithDialog(true); })
      ->setShortcut(QKeySequence::SaveAs);
  file->addAction(tr("&Close"), this, &MainWindow::closeActive)->setShortcut(QKeySequence::Close);
  file->addSeparator();
  createVideoActions(file);
  file->addSeparator();
  file->addAction(tr("&Quit"), this, &QWidget::close)->setShortcut(QKeySequence::Quit);
}

void MainWindow::openWithDialog(const QString& folderHint) {
  QString start;
  if (SceneDocument* d = activeDocument(); d != nullptr && !d->path().isEmpty()) {
    // <root>/<Folder>/<file>: start in the model root's folder of that kind
    QDir dir = QFileInfo(d->path()).absoluteDir();
    if (!folderHint.isEmpty() && dir.cdUp() && dir.exists(folderHint)) dir.cd(folderHint);
    start = dir.absolutePath();
  }
  const QString path = QFileDialog::getOpenFileName(
      this, folderHint.isEmpty() ? tr("Open scene") : tr("Open project"), start,
      tr("Scene files (*.xml);;All files (*)"));
  if (path.isEmpty()) return;
  QString error;
  if (!openFile(path, &error)) QMessageBox::warning(this, tr("Cannot open"), error);
}

bool MainWindow::saveActive(const QString& path, QString* error) {
  SceneDocument* doc = activeDocument();
  if (doc == nullptr) return false;
  const QString target = path.isEmpty() ? doc->path() : path;
  if (target.isEmpty()) {
    if (error != nullptr) *error = tr("the document has no file name yet");
    return false;
  }
  if (!doc->saveAs(target, error)) return false;
  rememberRecent(QFileInfo(target).absoluteFilePath());
  for (const auto& d : documents_) {
    if (d->document.get() == doc) d->window->setWindowTitle(doc->title() + "[*]");
  }
  statusBar()->showMessage(tr("Saved %1").arg(target));
  return true;
}

void MainWindow::saveWithDialog(bool askName) {
  SceneDocument* doc = activeDocument();
  if (doc == nullptr) return;
  QString target = doc->path();
  if (askName || target.isEmpty()) {
    target = QFileDialog::getSaveFileName(this, tr("Save scene"), doc->title(),
                                          tr("Scene files (*.xml)"));
    if (target.isEmpty()) return;
  }
  QString error;
  if (!saveActive(target, &error)) QMessageBox::warning(this, tr("Cannot save"), error);
}

bool MainWindow::importUrdf(const QString& urdfFile, const QString& robotFile, QString* error) {
  // ROS's own search path, when it is set
  std::vector<std::string> packagePaths;
  const QString ros = QProcessEnvironment::systemEnvironment().value("ROS_PACKAGE_PATH");
  for (const QString& dir : ros.split(':', Qt::SkipEmptyParts))
    packagePaths.push_back(dir.toStdString());
  std::string summary;
  try {
    summary = importUrdfFile(urdfFile.toStdString(), robotFile.toStdString(), packagePaths);
  } catch (const std::exception& e) {
    if (error != nullptr) *error = QString::fromStdString(e.what());
    return false;
  }
  if (!openFile(robotFile, error)) return false;
  statusBar()->showMessage(QString::fromStdString(summary));
  return true;
}

void MainWindow::importUrdfWithDialog() {
  const QString urdf = QFileDialog::getOpenFileName(this, tr("Import URDF"), QString(),
                                                    tr("URDF files (*.urdf);;All files (*)"));
  if (urdf.isEmpty()) return;
  // the robot file goes to <model root>/Robots/<name>.xml, its meshes to <model root>/Parts/
  const QString target = QFileDialog::getSaveFileName(
      this, tr("Save the imported robot as (model root/Robots/NAME.xml)"),
      QFileInfo(urdf).completeBaseName() + ".xml", tr("Robot files (*.xml)"));
  if (target.isEmpty()) return;
  QString error;
  if (!importUrdf(urdf, target, &error)) {
    QMessageBox::warning(this, tr("Cannot import URDF"), error);
  }
}

void MainWindow::rememberRecent(const QString& path) {
  ui::RecentFiles(kRecentKey, kMaxRecent).remember(path);
}

void MainWindow::fillRecentMenu() {
  ui::RecentFiles(kRecentKey, kMaxRecent).fill(recentMenu_, [this](const QString& path) {
    QString error;
    if (!openFile(path, &error)) QMessageBox::warning(this, tr("Cannot open"), error);
  });
}

}  // namespace bondsim::viewer
