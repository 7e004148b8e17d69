#include <optional>
#include <string>

#include "bondsim/bondgraph/end_point_text.h"
#include "bondsim/bondgraph/model_io.h"
#include "bondsim/files/file_error.h"
#include "bondsim/files/read_limited.h"
#include "element_readers.h"
#include "name_index.h"

namespace bondsim::bondgraph {

namespace {

using detail::Repeat;
using detail::XmlSource;

void checkRoot(const XmlSource& source, const char* tag) {
  const pugi::xml_node root = source.root();
  if (std::string(root.name()) != tag) {
    source.fail(root, "expected root element <" + std::string(tag) + ">");
  }
  const std::string version = source.required(root, "version");
  if (version != "1") source.fail(root, "unsupported version '" + version + "' (expected '1')");
}

void readRun(const XmlSource& source, pugi::xml_node node, RunSettings& run) {
  source.allowOnly(node, {"end", "interval", "max-step", "rtol", "atol", "suppress-alg"});
  source.children(node, {});
  run.endTime = source.number(node, "end", run.endTime);
  run.outputInterval = source.number(node, "interval", run.outputInterval);
  run.maxStep = source.number(node, "max-step", run.maxStep);
  run.relTol = source.number(node, "rtol", run.relTol);
  run.absTol = source.number(node, "atol", run.absTol);
  run.suppressAlgebraicErrorTest =
      source.boolean(node, "suppress-alg", run.suppressAlgebraicErrorTest);
  if (run.endTime <= 0.0) source.fail(node, "'end' must be positive");
  if (run.outputInterval <= 0.0) source.fail(node, "'interval' must be positive");
  if (run.maxStep < 0.0) source.fail(node, "'max-step' must not be negative");
  if (run.relTol <= 0.0 || run.absTol <= 0.0) source.fail(node, "tolerances must be positive");
}

Output readOutput(const XmlSource& source, pugi::xml_node node) {
  source.allowOnly(node, {"name", "expression", "units"});
  source.children(node, {});
  Output output{source.required(node, "name"), source.required(node, "expression"),
                source.line(node), source.optional(node, "units").value_or("")};
  if (!isIdentifier(output.name)) {
    source.fail(node, "output name '" + output.name + "' is not an identifier");
  }
  detail::checkExpression(source, node, output.expression);
  return output;
}

std::string readWholeFile(const std::filesystem::path& file) {
  std::optional<std::string> text;
  try {
    text = files::readFileLimited(file, kMaxModelFileBytes);
  } catch (const files::FileError& e) {
    throw ModelError(file.string(), 0, "", e.message());
  }
  if (!text) throw ModelError(file.string(), 0, "", "cannot open the file");
  return std::move(*text);
}

}  // namespace

Model readModelString(std::string_view xml, const std::string& sourceName) {
  const XmlSource source(xml, sourceName);
  checkRoot(source, "bondgraph");
  const pugi::xml_node root = source.root();
  source.allowOnly(root, {"version", "name"});
  Model model;
  model.sourceFile = sourceName;
  model.name = source.required(root, "name");
  std::vector<pugi::xml_node> parameters;
  pugi::xml_node document;
  detail::NameIndex outputNames;
  for (pugi::xml_node child : source.children(root, {{"description", Repeat::Once},
                                                     {"library", Repeat::Many},
                                                     {"run", Repeat::Once},
                                                     {"parameter", Repeat::Many},
                                                     {"document", Repeat::Once},
                                                     {"output", Repeat::Many}})) {
    const std::string tag = child.name();
    if (tag == "description") {
      source.allowOnly(child, {});
      model.description = source.text(child);
    } else if (tag == "library") {
      source.allowOnly(child, {"path"});
      source.children(child, {});
      model.libraryPaths.push_back(source.required(child, "path"));
      if (model.libraryPaths.back().empty()) source.fail(child, "empty library path");
    } else if (tag == "run") {
      readRun(source, child, model.run);
    } else if (tag == "parameter") {
      parameters.push_back(child);
    } else if (tag == "document") {
      document = child;
    } else {
      Output output = readOutput(source, child);
      if (const auto first = outputNames.add(output.name, output.line)) {
        source.fail(child, "duplicate output name '" + output.name + "' (first on line " +
                               std::to_string(*first) + ")");
      }
      model.outputs.push_back(std::move(output));
    }
  }
  if (!document) source.fail(root, "missing <document>");
  std::vector<Parameter> topParameters = detail::readParameters(source, parameters);
  model.root = detail::readDocument(source, document, {});
  model.root.parameters = std::move(topParameters);
  return model;
}

Model readModelFile(const std::filesystem::path& file) {
  return readModelString(readWholeFile(file), file.string());
}

ComponentDefinition readComponentString(std::string_view xml, const std::string& sourceName) {
  const XmlSource source(xml, sourceName);
  checkRoot(source, "component-definition");
  const pugi::xml_node root = source.root();
  source.allowOnly(root, {"version", "name"});
  ComponentDefinition definition;
  definition.sourceFile = sourceName;
  definition.name = source.required(root, "name");
  if (!isIdentifier(definition.name)) {
    source.fail(root, "library name '" + definition.name + "' is not an identifier");
  }
  std::vector<pugi::xml_node> ports;
  pugi::xml_node document;
  for (pugi::xml_node child : source.children(
           root,
           {{"description", Repeat::Once}, {"port", Repeat::Many}, {"document", Repeat::Once}})) {
    const std::string tag = child.name();
    if (tag == "description") {
      source.allowOnly(child, {});
      definition.description = source.text(child);
    } else if (tag == "port") {
      ports.push_back(child);
      definition.ports.push_back(detail::readPort(source, child, nullptr));
    } else {
      document = child;
    }
  }
  detail::checkUniquePorts(source, ports, definition.ports);
  if (!document) source.fail(root, "missing <document>");
  const detail::PortOwner owner{&definition.ports, root,
                                "library component '" + definition.name + "'", 1};
  definition.document = detail::readDocument(source, document, owner);
  return definition;
}

ComponentDefinition readComponentFile(const std::filesystem::path& file) {
  return readComponentString(readWholeFile(file), file.string());
}

}  // namespace bondsim::bondgraph
