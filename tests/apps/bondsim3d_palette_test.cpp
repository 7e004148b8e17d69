// the viewer follows the application palette: on a dark theme as on a light one, every text it
// colours itself stays legible (WCAG contrast 4.5:1); BONDSIM_DOC_IMAGES=DIR also writes the
// picture of the viewer in a dark theme for docs/viewer.md
#include <QApplication>
#include <QLabel>
#include <QPlainTextEdit>
#include <QStyle>
#include <QStyleFactory>
#include <QTest>
#include <QTextBlock>
#include <QTextLayout>
#include <QTreeWidget>

#include "bondsim/ui/surface_format.h"
#include "main_window.h"
#include "scene_view.h"
#include "tree_pane.h"
#include "viewer_palette.h"

using namespace bondsim::viewer;

namespace {

// a dark palette as themes give it (Fusion's roles, dark greys, light text)
QPalette darkPalette() {
  QPalette p;
  const QColor window(0x35, 0x35, 0x35), base(0x24, 0x24, 0x24), text(0xe6, 0xe6, 0xe6);
  p.setColor(QPalette::Window, window);
  p.setColor(QPalette::WindowText, text);
  p.setColor(QPalette::Base, base);
  p.setColor(QPalette::AlternateBase, window);
  p.setColor(QPalette::Text, text);
  p.setColor(QPalette::Button, window);
  p.setColor(QPalette::ButtonText, text);
  p.setColor(QPalette::ToolTipBase, base);
  p.setColor(QPalette::ToolTipText, text);
  p.setColor(QPalette::Highlight, QColor(0x2a, 0x82, 0xda));
  p.setColor(QPalette::HighlightedText, Qt::white);
  p.setColor(QPalette::PlaceholderText, QColor(0x90, 0x90, 0x90));
  p.setColor(QPalette::Disabled, QPalette::Text, QColor(0x80, 0x80, 0x80));
  p.setColor(QPalette::Disabled, QPalette::WindowText, QColor(0x80, 0x80, 0x80));
  p.setColor(QPalette::Disabled, QPalette::ButtonText, QColor(0x80, 0x80, 0x80));
  return p;
}

// every foreground the highlighter put on the XML pane's lines
QList<QColor> xmlColours(QPlainTextEdit* xml) {
  QList<QColor> out;
  for (QTextBlock b = xml->document()->begin(); b.isValid(); b = b.next()) {
    for (const QTextLayout::FormatRange& r : b.layout()->formats()) {
      if (!out.contains(r.format.foreground().color())) out << r.format.foreground().color();
    }
  }
  return out;
}

// every attribute row's text colour in the tree
QList<QColor> attributeColours(QTreeWidget* tree) {
  QList<QColor> out;
  std::function<void(QTreeWidgetItem*)> walk = [&](QTreeWidgetItem* item) {
    if (item->data(0, TreePane::kKindRole).toString() == "attribute") {
      out << item->foreground(0).color();
    }
    for (int i = 0; i < item->childCount(); ++i) walk(item->child(i));
  };
  for (int i = 0; i < tree->topLevelItemCount(); ++i) walk(tree->topLevelItem(i));
  return out;
}

}  // namespace

class PaletteTest : public QObject {
  Q_OBJECT

  // every colour the viewer chose itself is legible on the palette it shows
  void checkLegible(MainWindow& w) {
    const QColor base = w.xmlPane()->palette().color(QPalette::Base);
    const QList<QColor> xml = xmlColours(w.xmlPane());
    QVERIFY(xml.size() >= 3);  // tags, names, values
    for (const QColor& c : xml) {
      QVERIFY2(contrastRatio(c, base) >= 4.5, qPrintable(c.name() + " on " + base.name() + ": " +
                                                         QString::number(contrastRatio(c, base))));
    }
    const QList<QColor> rows = attributeColours(w.treePane());
    QVERIFY(!rows.isEmpty());
    const QColor treeBase = w.treePane()->palette().color(QPalette::Base);
    for (const QColor& c : rows) {
      QVERIFY2(contrastRatio(c, treeBase) >= 4.5, qPrintable(c.name() + " on " + treeBase.name()));
    }
    const QPalette& p = w.palette();
    const ViewerColours mine = viewerColours(p);
    QVERIFY2(contrastRatio(mine.warning, p.color(QPalette::Window)) >= 4.5,
             qPrintable(mine.warning.name()));
    // the status bar's read-outs use the palette's own text colour
    QCOMPARE(w.timeLabel()->palette().color(QPalette::WindowText), p.color(QPalette::WindowText));
    QVERIFY(w.timeLabel()->styleSheet().isEmpty());
  }

 private Q_SLOTS:
  void aDarkThemeIsLegible() {
    QApplication::setPalette(darkPalette());
    MainWindow w;
    QString error;
    QVERIFY2(w.openFile(BONDSIM_SOURCE_DIR "/tests/render/data/Robots/NestedArm.xml", &error),
             qPrintable(error));
    QVERIFY(isDarkPalette(w.palette()));
    checkLegible(w);
    QApplication::setPalette(QApplication::style()->standardPalette());
  }

  void aLightThemeIsLegible() {
    QApplication::setPalette(QApplication::style()->standardPalette());
    MainWindow w;
    QString error;
    QVERIFY2(w.openFile(BONDSIM_SOURCE_DIR "/tests/render/data/Robots/NestedArm.xml", &error),
             qPrintable(error));
    QVERIFY(!isDarkPalette(w.palette()));
    checkLegible(w);
  }

  void aThemeChangeRecoloursTheOpenWindow() {
    QApplication::setPalette(QApplication::style()->standardPalette());
    MainWindow w;
    QString error;
    QVERIFY2(w.openFile(BONDSIM_SOURCE_DIR "/tests/render/data/Robots/NestedArm.xml", &error),
             qPrintable(error));
    const QList<QColor> light = xmlColours(w.xmlPane());
    QApplication::setPalette(darkPalette());
    QTRY_VERIFY(isDarkPalette(w.xmlPane()->palette()));
    QTRY_VERIFY(xmlColours(w.xmlPane()) != light);
    checkLegible(w);
    QApplication::setPalette(QApplication::style()->standardPalette());
  }

  // the picture of docs/viewer.md: the Robotino in a dark theme
  void docImageOfTheDarkTheme() {
    QApplication::setPalette(darkPalette());
    MainWindow w;
    w.resize(1280, 800);
    QString error;
    QVERIFY2(w.openFile(BONDSIM_SOURCE_DIR "/models/robotino/Projects/Robotino.xml", &error),
             qPrintable(error));
    w.activeDocument()->applyJointValues({{"Robotino/Phi", 0.5}});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.activeView()->setCameraView(bondsim::render::CameraView::Iso, 4.0);
    QTest::qWait(300);
    const QImage image = w.grab().toImage();
    QCOMPARE(image.size(), w.size() * w.devicePixelRatio());
    // the tree's background is the dark base, not a light default
    const QPoint inTree =
        w.treePane()->mapTo(&w, QPoint(w.treePane()->width() - 8, w.treePane()->height() - 8));
    QVERIFY2(QColor(image.pixel(inTree)).lightnessF() < 0.3,
             qPrintable(QColor(image.pixel(inTree)).name()));
    const QByteArray dir = qgetenv("BONDSIM_DOC_IMAGES");
    if (!dir.isEmpty()) {
      const QString file = QString::fromLocal8Bit(dir) + "/viewer_dark.png";
      QVERIFY2(image.save(file, "PNG"), qPrintable(file));
      qInfo("wrote %s", qPrintable(file));
    }
    QApplication::setPalette(QApplication::style()->standardPalette());
  }
};

int main(int argc, char** argv) {
  bondsim::ui::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("BondSimTest");
  // Fusion draws with the palette's roles everywhere (the platform style may not)
  QApplication::setStyle(QStyleFactory::create("Fusion"));
  PaletteTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "bondsim3d_palette_test.moc"
