#include "fake_scene.h"

#include <fstream>
#include <sstream>

namespace bondsim::ipc::testing {

SceneNames fakeScene() {
  return {{"base/x", "base/y", "base/theta", "arm/lift"}, {"tool", "marker"}};
}

Hello fakeHello(std::vector<std::string> joints, std::vector<std::string> probes) {
  return Hello{"fake", 0, std::move(joints), std::move(probes), "", "", 0.0, 0.0};
}

Hello baseHello() {
  return fakeHello({"base/x", "base/y", "base/theta"}, {"tool", "marker"});
}

std::vector<ProbePoint> fakeProbes(const Hello& hello, const Frame& frame) {
  double x = 0.0, y = 0.0, theta = 0.0;
  for (std::size_t i = 0; i < hello.jointNames.size() && i < frame.jointValues.size(); ++i) {
    const std::string& joint = hello.jointNames[i];
    if (joint == "base/x") x = frame.jointValues[i];
    if (joint == "base/y") y = frame.jointValues[i];
    if (joint == "base/theta") theta = frame.jointValues[i];
  }
  std::vector<ProbePoint> points;
  for (const std::string& probe : hello.probeNames) {
    if (probe == "tool") points.push_back({x, y, 0.0});
    if (probe == "marker") points.push_back({x - theta, 2.0 * y, theta});
  }
  return points;
}

std::vector<double> fakeValues(int k, std::size_t joints) {
  const double kk = static_cast<double>(k);
  std::vector<double> values = {0.1 * kk, 1.0 / (kk + 3.0), -0.01 * kk};
  values.resize(joints, 0.5);
  return values;
}

void appendLine(const std::string& path, const std::string& line) {
  std::ofstream out(path, std::ios::app);
  out << line << '\n';
  out.flush();
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace bondsim::ipc::testing
