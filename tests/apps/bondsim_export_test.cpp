// File > Export Diagram (SVG, PDF, PNG), File > Print (through QPrinter to a PDF file), and the
// View menu's docks and Reset Layout
#include <QAction>
#include <QDockWidget>
#include <QFile>
#include <QImage>
#include <QPainter>
#include <QPrinter>
#include <QStatusBar>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

#include "diagram_print.h"
#include "diagram_scene.h"
#include "document_tab.h"
#include "modeller_window.h"
#include "tutorial_images.h"

using namespace bondsim::modeller;

namespace {

QByteArray bytesOf(const QString& file) {
  QFile f(file);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

const QString kRobotino = QString(BONDSIM_SOURCE_DIR) + "/models/robotino/robotino.bgm";

}  // namespace

class BondsimExportTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void svgParsesAndDrawsTheDiagram() {
    QTemporaryDir dir;
    ModellerWindow window;
    QVERIFY(window.openFile(kRobotino));
    QVERIFY(window.currentTab()->openPath({"Chassis"}));
    const QString file = dir.filePath("chassis.svg");
    QCOMPARE(window.exportDiagram(file), QString());
    const QByteArray svg = bytesOf(file);
    QXmlStreamReader xml(svg);
    int texts = 0;
    QString root;
    QStringList words;
    while (!xml.atEnd()) {
      if (xml.readNext() == QXmlStreamReader::StartElement) {
        if (root.isEmpty()) root = xml.name().toString();
        if (xml.name() == QLatin1String("text")) {
          ++texts;
          words << xml.readElementText(QXmlStreamReader::IncludeChildElements).trimmed();
        }
      }
    }
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    QCOMPARE(root, QString("svg"));
    QVERIFY2(texts > 20, qPrintable(QString("%1 texts").arg(texts)));
    for (const char* name : {"Dynamics", "Driver1", "Driver3", "Axle2", "omegaref"})
      QVERIFY2(words.contains(name), name);
    // and Qt's own renderer draws it
    QSvgRenderer renderer(file);
    QVERIFY(renderer.isValid());
    QImage image(renderer.defaultSize(), QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    renderer.render(&painter);
    painter.end();
    const QString problem = testing::trivialImageProblem(image);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    QCOMPARE(window.statusBar()->currentMessage(), "Exported " + file);
  }

  void pdfAndPngAreWritten() {
    QTemporaryDir dir;
    ModellerWindow window;
    QVERIFY(window.openFile(kRobotino));
    DiagramScene* scene = window.currentTab()->scene();
    const QString pdf = dir.filePath("top.pdf"), png = dir.filePath("top.png");
    QCOMPARE(window.exportDiagram(pdf), QString());
    const QByteArray bytes = bytesOf(pdf);
    QVERIFY2(bytes.size() > 4000, qPrintable(QString("%1 bytes").arg(bytes.size())));
    QVERIFY(bytes.startsWith("%PDF-"));
    QVERIFY(bytes.trimmed().endsWith("%%EOF"));
    QCOMPARE(window.exportDiagram(png), QString());
    const QImage image(png);
    const QSizeF expected = (scene->itemsBoundingRect().size() + QSizeF(40, 40)) * 2;
    QVERIFY(std::abs(image.width() - expected.width()) <= 1);
    QVERIFY(std::abs(image.height() - expected.height()) <= 1);
    const QString problem = testing::trivialImageProblem(image);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    // the grid and the selection are back as they were
    QCOMPARE(scene->grid(), 10.0);
  }

  void badTargetsAreRefusedByName() {
    QTemporaryDir dir;
    ModellerWindow window;
    QCOMPARE(window.exportDiagram(dir.filePath("x.svg")), QString("there is no diagram to export"));
    QVERIFY(window.openFile(kRobotino));
    const QString text = dir.filePath("diagram.txt");
    QCOMPARE(window.exportDiagram(text), text + ": the diagram is exported as .svg, .pdf or .png");
    const QString missing = dir.filePath("no/such/folder/d.svg");
    const QString problem = window.exportDiagram(missing);
    QVERIFY2(problem.contains(missing), qPrintable(problem));
    QVERIFY(!QFile::exists(missing));
  }

  void theViewMenuReShowsDocksAndResetsTheLayout() {
    ModellerWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    auto* plots = window.findChild<QDockWidget*>("Plots");
    auto* palette = window.findChild<QDockWidget*>("Palette");
    QVERIFY(plots != nullptr && palette != nullptr);
    QAction* showPlots = window.action("showPlots");
    QVERIFY(showPlots != nullptr && showPlots->isChecked());
    showPlots->trigger();
    QVERIFY(!plots->isVisible());
    showPlots->trigger();
    QVERIFY(plots->isVisible());
    // docks closed and moved come back where they started
    plots->close();
    window.removeDockWidget(palette);
    window.addDockWidget(Qt::RightDockWidgetArea, palette);
    palette->show();
    QCOMPARE(window.dockWidgetArea(palette), Qt::RightDockWidgetArea);
    window.action("resetLayout")->trigger();
    QVERIFY(plots->isVisible());
    QCOMPARE(window.dockWidgetArea(palette), Qt::LeftDockWidgetArea);
    QCOMPARE(window.dockWidgetArea(plots), Qt::RightDockWidgetArea);
  }

  // printing takes the path File > Print takes after its dialog: here into a PDF file
  void printsTheDiagram() {
    QTemporaryDir dir;
    ModellerWindow window;
    QVERIFY(window.openFile(kRobotino));
    QVERIFY(window.action("print") != nullptr);
    QCOMPARE(window.action("print")->shortcut(), QKeySequence(QKeySequence::Print));
    QVERIFY(window.currentTab()->openPath({"Chassis"}));
    DiagramScene& scene = *window.currentTab()->scene();
    const double grid = scene.grid();
    QPrinter printer(QPrinter::HighResolution);
    printer.setOutputFormat(QPrinter::PdfFormat);
    const QString file = dir.filePath("chassis-print.pdf");
    printer.setOutputFileName(file);
    QCOMPARE(printDiagram(scene, printer), QString());
    const QByteArray pdf = bytesOf(file);
    QVERIFY(pdf.startsWith("%PDF-"));
    QVERIFY2(pdf.size() > 2000, qPrintable(QString::number(pdf.size())));
    QCOMPARE(scene.grid(), grid);  // the grid comes back after printing
    // a printer that cannot write is named in the answer
    QPrinter bad(QPrinter::HighResolution);
    bad.setOutputFormat(QPrinter::PdfFormat);
    bad.setOutputFileName(dir.filePath("missing/x.pdf"));
    const QString problem = printDiagram(scene, bad);
    QVERIFY2(problem.contains("missing/x.pdf"), qPrintable(problem));
  }
};

QTEST_MAIN(BondsimExportTest)
#include "bondsim_export_test.moc"
