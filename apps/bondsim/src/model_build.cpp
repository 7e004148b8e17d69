#include "model_build.h"

#include <regex>

#include "bondsim/bondgraph/library.h"
#include "bondsim/bondgraph/model_error.h"
#include "bondsim/dae/solver_error.h"
#include "bondsim/diagram/component_ports.h"

namespace bondsim::modeller {

dae::CompileOptions compileOptionsFor(const bondgraph::Model& model,
                                      std::shared_ptr<bondgraph::Library>& library) {
  library = std::make_shared<bondgraph::Library>(bondgraph::Library::forModel(model));
  dae::CompileOptions options;
  const std::string file = model.sourceFile;
  options.resolver = [library, file](const std::string& name, const bondgraph::Component& referrer)
      -> const bondgraph::ComponentDefinition& {
    return library->find(name, file, referrer.line, "<component name=\"" + referrer.name + "\">");
  };
  return options;
}

BuildError locateError(const std::string& file, int line, const std::string& element,
                       const std::string& message,
                       const std::function<int(const BuildError&)>& dimensionOf) {
  BuildError e{{}, file, line, {}, {}, {}};
  static const std::regex component(R"(<component name=\"([^\"]+)\">)");
  std::smatch m;
  std::string dotted;
  if (std::regex_search(element, m, component)) {
    dotted = m[1].str();
    e.document = pathFromText(dotted);
    e.component = e.document.back();
    e.document.pop_back();
  }
  static const std::regex port(R"(port '([A-Za-z0-9_.]+)')");
  if (std::regex_search(message, m, port)) {
    const std::string p = m[1].str();
    const auto dot = p.rfind('.');
    e.port = dot == std::string::npos ? p : p.substr(dot + 1);
  }
  // the compiler's "port 'p' element 0 is not connected" in the user's words
  std::string words = message;
  static const std::regex element0(R"(^port '([A-Za-z0-9_]+)' element ([0-9]+) (.*)$)");
  if (!dotted.empty() && std::regex_match(message, m, element0)) {
    const int dimension = dimensionOf ? dimensionOf(e) : 0;
    words = "port " + m[1].str() + (dimension > 1 ? "[" + m[2].str() + "]" : "") + " of " + dotted +
            " " + m[3].str();
  } else if (!dotted.empty()) {
    words = dotted + ": " + message;
  } else if (!element.empty()) {
    words = element + ": " + message;
  }
  // an unsaved model has no file and no line to name
  const std::string where =
      file.empty() ? "" : file + (line > 0 ? ":" + std::to_string(line) : "") + ": ";
  e.text = where + words;
  return e;
}

namespace {

// the dimension of the port an error names, following library references down its path
int portDimension(const bondgraph::Model& model, const bondgraph::Library& library,
                  const BuildError& e) {
  try {
    const bondgraph::Document* d = &model.root;
    DocumentPath path = e.document;
    path.push_back(e.component);
    const bondgraph::Component* c = nullptr;
    for (std::size_t i = 0; i < path.size(); ++i) {
      c = d->component(path[i]);
      if (c == nullptr) return 0;
      if (i + 1 == path.size()) break;
      if (c->document) {
        d = c->document.get();
      } else if (!c->reference.empty()) {
        d = &library.find(c->reference, model.sourceFile, c->line, c->name).document;
      } else {
        return 0;
      }
    }
    for (const auto& p : diagram::componentPorts(*c, library, model.sourceFile))
      if (p.spec.name == e.port) return p.spec.dimension;
  } catch (const std::exception&) {
  }
  return 0;
}

}  // namespace

BuildResult buildModel(const bondgraph::Model& model, bool energy,
                       const std::vector<std::string>& live) {
  BuildResult result;
  try {
    std::shared_ptr<bondgraph::Library> library;
    dae::CompileOptions options = compileOptionsFor(model, library);
    options.energy = energy;
    options.liveParameters = live;
    bondgraph::checkReferences(model, *library);
    auto compiled = std::make_shared<dae::CompiledModel>(dae::compileModel(model, options));
    result.sizeReport = compiled->info().sizeReport;
    result.compiled = std::move(compiled);
  } catch (const bondgraph::ModelError& e) {
    const bondgraph::Library library = bondgraph::Library::forModel(model);
    result.errors.push_back(
        locateError(e.file(), e.line(), e.element(), e.message(),
                    [&](const BuildError& error) { return portDimension(model, library, error); }));
  } catch (const std::exception& e) {
    result.errors.push_back(BuildError{e.what(), model.sourceFile, 0, {}, {}, {}});
  }
  return result;
}

}  // namespace bondsim::modeller
