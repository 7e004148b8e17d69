#include "tutorial_images.h"

#include <QHash>
#include <QRegularExpression>
#include <QtGlobal>

namespace bondsim::modeller::testing {

QString tutorialImageFolder(const QString& fallback) {
  const QByteArray folder = qgetenv("BONDSIM_DOC_IMAGES");
  return folder.isEmpty() ? fallback : QString::fromLocal8Bit(folder);
}

QString trivialImageProblem(const QImage& image, int minWidth, int minHeight) {
  if (image.isNull()) return "no image";
  if (image.width() < minWidth || image.height() < minHeight)
    return QString("%1x%2 px is smaller than %3x%4")
        .arg(image.width())
        .arg(image.height())
        .arg(minWidth)
        .arg(minHeight);
  const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
  QHash<QRgb, qint64> counts;
  for (int y = 0; y < rgb.height(); ++y) {
    const auto* line = reinterpret_cast<const QRgb*>(rgb.constScanLine(y));
    for (int x = 0; x < rgb.width(); ++x) ++counts[line[x]];
  }
  qint64 most = 0;
  for (auto it = counts.cbegin(); it != counts.cend(); ++it) most = std::max(most, it.value());
  const double share =
      static_cast<double>(most) / (static_cast<double>(rgb.width()) * rgb.height());
  if (share > 0.97) return QString("one colour covers %1 % of it").arg(100 * share, 0, 'f', 1);
  if (counts.size() < 16) return QString("it has only %1 colours").arg(counts.size());
  return {};
}

QStringList referencedTutorialImages(const QString& markdown) {
  QStringList names;
  static const QRegularExpression ref(R"(images/(tutorial_[A-Za-z0-9_]+\.png))");
  for (auto it = ref.globalMatch(markdown); it.hasNext();) {
    const QString name = it.next().captured(1);
    if (!names.contains(name)) names << name;
  }
  return names;
}

}  // namespace bondsim::modeller::testing
