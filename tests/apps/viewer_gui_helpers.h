#pragma once

// shared steps of the viewer's window tests

#include <QString>
#include <QTest>

#include "main_window.h"

namespace bondsim::viewer::test {

/// Shows `window`, waits until it is exposed and opens tests/render/data/Robots/NestedArm.xml;
/// returns "" or what went wrong.
inline QString showNestedArm(MainWindow& window) {
  window.show();
  if (!QTest::qWaitForWindowExposed(&window)) return QStringLiteral("the window was not exposed");
  QString error;
  if (!window.openFile(BONDSIM_SOURCE_DIR "/tests/render/data/Robots/NestedArm.xml", &error))
    return error.isEmpty() ? QStringLiteral("NestedArm.xml did not open") : error;
  return {};
}

}  // namespace bondsim::viewer::test
