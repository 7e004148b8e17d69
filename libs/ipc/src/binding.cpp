#include "bondsim/ipc/binding.h"

#include <charconv>
#include <cmath>
#include <set>
#include <utility>

namespace bondsim::ipc {

namespace {

// the list texts together may take this many bytes; the rest of the message is tiny
constexpr std::size_t kListBudgetBytes = 28000;

// shortest round-trip text of a number, independent of the locale
std::string numberText(double v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  return std::string(text, end);
}

std::string quoted(const std::string& name) {
  return "'" + name + "'";
}

// cuts at most kMaxStringBytes, never inside a multi-byte UTF-8 character
std::string cutText(std::string text) {
  if (text.size() <= kMaxStringBytes) return text;
  std::size_t end = kMaxStringBytes;
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0u) == 0x80u) --end;
  text.resize(end);
  return text;
}

std::vector<std::string> cutList(std::vector<std::string> list, const char* kind) {
  std::vector<std::string> kept;
  std::size_t bytes = 0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    std::string text = cutText(std::move(list[i]));
    // keep room for the closing "... and N more" line
    const bool last = i + 1 == list.size();
    const bool fits = bytes + text.size() + 2 <= kListBudgetBytes &&
                      (last ? kept.size() < kMaxListCount : kept.size() + 1 < kMaxListCount);
    if (!fits) {
      kept.push_back("... and " + std::to_string(list.size() - i) + " more " + kind);
      return kept;
    }
    bytes += text.size() + 2;
    kept.push_back(std::move(text));
  }
  return kept;
}

}  // namespace

BindingReport bindToScene(const Hello& hello, const SceneNames& scene) {
  const std::set<std::string> sceneJoints(scene.joints.begin(), scene.joints.end());
  const std::set<std::string> sceneProbes(scene.probes.begin(), scene.probes.end());
  BindingReport report;
  std::set<std::string> driven;
  for (const std::string& joint : hello.jointNames) {
    if (sceneJoints.count(joint) == 0) {
      report.errors.push_back("unknown joint " + quoted(joint) +
                              ": the scene has no joint with this path");
    } else if (!driven.insert(joint).second) {
      report.errors.push_back("joint " + quoted(joint) + " is named twice in the hello");
    }
  }
  std::set<std::string> asked;
  for (const std::string& probe : hello.probeNames) {
    if (sceneProbes.count(probe) == 0) {
      report.errors.push_back("unknown probe " + quoted(probe) +
                              ": the scene has no probe with this name");
    } else if (!asked.insert(probe).second) {
      report.warnings.push_back("probe " + quoted(probe) + " is asked for twice");
    }
  }
  // the trace colour channel: any name, a finite range with min <= max (equal: the values seen)
  if (!hello.colourName.empty() &&
      !(std::isfinite(hello.colourMin) && std::isfinite(hello.colourMax) &&
        hello.colourMin <= hello.colourMax)) {
    report.errors.push_back("trace colour channel " + quoted(hello.colourName) +
                            " has no valid range (min " + numberText(hello.colourMin) + ", max " +
                            numberText(hello.colourMax) + ")");
  }
  if (hello.colourName.empty() && !hello.colourUnits.empty()) {
    report.errors.push_back("the hello gives trace colour units " + quoted(hello.colourUnits) +
                            " but names no trace colour channel");
  }
  // scene order, so that the warnings read like the scene tree
  for (const std::string& joint : scene.joints) {
    if (driven.count(joint) == 0) {
      report.warnings.push_back("scene joint " + quoted(joint) + " is not driven by model " +
                                quoted(hello.modelName) + "; it keeps its pose");
      driven.insert(joint);  // a scene listing a joint twice warns once
    }
  }
  report.ok = report.errors.empty();
  return report;
}

BindingReport fitToProtocol(BindingReport report) {
  report.errors = cutList(std::move(report.errors), "errors");
  report.warnings = cutList(std::move(report.warnings), "warnings");
  return report;
}

}  // namespace bondsim::ipc
