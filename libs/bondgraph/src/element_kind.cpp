#include "bondsim/bondgraph/element_kind.h"

#include <array>
#include <utility>

namespace bondsim::bondgraph {

namespace {

constexpr std::array<std::pair<ElementKind, std::string_view>, 20> kNames{{
    {ElementKind::SE, "SE"},
    {ElementKind::SF, "SF"},
    {ElementKind::C, "C"},
    {ElementKind::I, "I"},
    {ElementKind::R, "R"},
    {ElementKind::TF, "TF"},
    {ElementKind::GY, "GY"},
    {ElementKind::ZeroJunction, "0"},
    {ElementKind::OneJunction, "1"},
    {ElementKind::Input, "input"},
    {ElementKind::Function, "function"},
    {ElementKind::Integrator, "integrator"},
    {ElementKind::Differentiator, "differentiator"},
    {ElementKind::Summator, "summator"},
    {ElementKind::Gain, "gain"},
    {ElementKind::Node, "node"},
    {ElementKind::XTPlot, "xt-plot"},
    {ElementKind::XYPlot, "xy-plot"},
    {ElementKind::Ipc, "ipc"},
    {ElementKind::Word, "word"},
}};

PortSpec power(const char* name, PowerDirection d) {
  return {name, PortKind::Power, d, 1};
}
PortSpec input(const char* name) {
  return {name, PortKind::SignalIn, PowerDirection::In, 1};
}
PortSpec output(const char* name) {
  return {name, PortKind::SignalOut, PowerDirection::Out, 1};
}

}  // namespace

std::string_view kindName(ElementKind kind) {
  for (const auto& [k, name] : kNames) {
    if (k == kind) return name;
  }
  return "?";
}

std::optional<ElementKind> kindFromName(std::string_view name) {
  for (const auto& [k, n] : kNames) {
    if (n == name) return k;
  }
  return std::nullopt;
}

bool isBondGraphElement(ElementKind kind) {
  return kind == ElementKind::SE || kind == ElementKind::SF || kind == ElementKind::C ||
         kind == ElementKind::I || kind == ElementKind::R || kind == ElementKind::TF ||
         kind == ElementKind::GY || kind == ElementKind::ZeroJunction ||
         kind == ElementKind::OneJunction;
}

bool isSignalBlock(ElementKind kind) {
  return !isBondGraphElement(kind) && kind != ElementKind::Word;
}

bool hasDeclaredPorts(ElementKind kind) {
  return fixedPorts(kind).empty();
}

std::vector<PortSpec> fixedPorts(ElementKind kind) {
  switch (kind) {
    case ElementKind::SE:
    case ElementKind::SF:
      return {power("p", PowerDirection::Out)};
    case ElementKind::C:
    case ElementKind::I:
    case ElementKind::R:
      return {power("p", PowerDirection::In)};
    case ElementKind::TF:
    case ElementKind::GY:
      return {power("1", PowerDirection::In), power("2", PowerDirection::Out)};
    case ElementKind::Input:
      return {output("y")};
    case ElementKind::Integrator:
    case ElementKind::Differentiator:
    case ElementKind::Gain:
      return {input("u"), output("y")};
    default:
      return {};
  }
}

bool isTextProperty(std::string_view name) {
  return name == "signs" || name == "title" || name == "joints" || name == "probes" ||
         name == "error-control" || name == "trace-colour" || name == "trace-units" ||
         name == "trace-range";
}

std::vector<std::string> startPropertyNames(ElementKind kind) {
  switch (kind) {
    case ElementKind::SE:
    case ElementKind::SF:
    case ElementKind::C:
    case ElementKind::I:
    case ElementKind::R:
      return {"e_start", "f_start"};
    case ElementKind::TF:
    case ElementKind::GY:
      return {"e1_start", "f1_start", "e2_start", "f2_start"};
    case ElementKind::ZeroJunction:
      return {"e_start"};
    case ElementKind::OneJunction:
      return {"f_start"};
    case ElementKind::Input:
    case ElementKind::Gain:
      return {"y_start"};
    default:
      return {};
  }
}

std::vector<std::string> propertyNames(ElementKind kind) {
  switch (kind) {
    case ElementKind::SE:
      return {"e"};
    case ElementKind::SF:
      return {"f"};
    case ElementKind::C:
      return {"e", "q0", "rtol", "atol"};
    case ElementKind::I:
      return {"f", "p0", "rtol", "atol"};
    case ElementKind::R:
      return {"e", "f"};
    case ElementKind::TF:
      return {"m", "m_flow"};
    case ElementKind::GY:
      return {"r"};
    case ElementKind::Input:
    case ElementKind::Function:
      return {"y"};
    case ElementKind::Integrator:
      return {"y0", "error-control", "rtol", "atol"};
    case ElementKind::Summator:
      return {"signs"};
    case ElementKind::Gain:
      return {"k"};
    case ElementKind::XTPlot:
    case ElementKind::XYPlot:
      return {"title"};
    case ElementKind::Ipc:
      return {"joints", "probes", "trace-colour", "trace-units", "trace-range"};
    default:
      return {};
  }
}

}  // namespace bondsim::bondgraph
