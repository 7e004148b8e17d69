// helpers shared by the viewer's recording GUI tests: the cart-driving model, pixel counts and
// an event-loop wait
#pragma once

#include <QByteArray>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QString>
#include <QTest>

#include "bondsim/render/rgb_image.h"

namespace bondsim::viewer::testing {

/// The circle model (tests/apps/data/connected_circle.bgm) driving TraceCart's joints and asking
/// for its centre probe, written as `folder`/`name`.bgm; empty on failure.
inline QString writeCartModel(const QString& folder, const QString& name) {
  QFile in(BONDSIM_SOURCE_DIR "/tests/apps/data/connected_circle.bgm");
  if (!in.open(QIODevice::ReadOnly)) return {};
  QByteArray model = in.readAll();
  model.replace("base/x base/y base/theta", "TraceCart/x TraceCart/y TraceCart/theta");
  model.replace("tool.x tool.y time", "TraceCart/center.x TraceCart/center.y time");
  QDir().mkpath(folder);
  const QString file = folder + "/" + name + ".bgm";
  QFile out(file);
  if (!out.open(QIODevice::WriteOnly)) return {};
  out.write(model);
  return file;
}

/// Pixels where some channel of `a` and `b` differs by more than `threshold`.
inline int pixelsOffBy(const render::RgbImage& a, const render::RgbImage& b, int threshold) {
  int n = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      n += render::channelDistance(a.pixel(x, y), b.pixel(x, y)) > threshold ? 1 : 0;
    }
  }
  return n;
}

/// Serves the event loop until `done()` or `ms` milliseconds passed; returns done().
template <typename F>
bool waitUntil(F done, int ms) {
  QElapsedTimer clock;
  clock.start();
  while (!done() && clock.elapsed() < ms) QTest::qWait(10);
  return done();
}

}  // namespace bondsim::viewer::testing
