// scripts/modeller-images.sh takes every picture docs/modeller.md shows, from the apps
// themselves: each one is written and is a real picture (not blank, not tiny)
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include "tutorial_images.h"

using bondsim::modeller::testing::trivialImageProblem;

class ModellerImagesTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void theScriptTakesEveryPictureOfTheDoc() {
    QTemporaryDir dir;
    QProcess script;
    script.setProcessChannelMode(QProcess::MergedChannels);
    script.start(
        "bash", {BONDSIM_SOURCE_DIR "/scripts/modeller-images.sh", BONDSIM_BINARY_DIR, dir.path()});
    QVERIFY(script.waitForFinished(600000));
    const QString log = QString::fromUtf8(script.readAll());
    QVERIFY2(script.exitCode() == 0, qPrintable(log));
    // every picture the page shows is one the script takes
    QFile page(BONDSIM_SOURCE_DIR "/docs/modeller.md");
    QVERIFY(page.open(QIODevice::ReadOnly));
    const QString markdown = QString::fromUtf8(page.readAll());
    QStringList shown;
    for (const auto& m :
         QRegularExpression(R"(\(images/(modeller_[a-z_]+\.png)\))").globalMatch(markdown))
      shown << m.captured(1);
    QVERIFY(shown.size() >= 10);
    for (const char* needed : {"modeller_robotino_top_level.png", "modeller_robotino_chassis.png",
                               "modeller_robotino_dynamics.png", "modeller_robotino_wheel.png",
                               "modeller_live_plot.png", "modeller_robotino_outputs.png"})
      QVERIFY2(shown.contains(needed), needed);
    for (const QString& name : shown) {
      const QImage image(dir.filePath(name));
      QVERIFY2(!image.isNull(), qPrintable(name + " was not taken:\n" + log));
      // the windows are 1280x800 or more; the Run dialog is a dialog
      const bool dialog = name == "modeller_run_dialog.png";
      const QString problem = trivialImageProblem(image, dialog ? 400 : 1000, dialog ? 300 : 700);
      QVERIFY2(problem.isEmpty(), qPrintable(name + ": " + problem));
    }
  }
};

QTEST_MAIN(ModellerImagesTest)
#include "modeller_images_test.moc"
