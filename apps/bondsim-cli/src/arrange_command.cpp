#include "arrange_command.h"

#include <exception>
#include <filesystem>

#include "bondsim/bondgraph/library.h"
#include "bondsim/bondgraph/model_io.h"
#include "bondsim/diagram/arrange.h"
#include "bondsim/diagram/component_ports.h"

namespace bondsim::cli {

namespace {

// arranges `document` and every inline document inside it; returns how many were laid out
int arrangeAll(bondgraph::Document& document, const bondgraph::Library& library,
               const std::string& file) {
  int count = 0;
  for (auto& c : document.components)
    if (c.document) count += arrangeAll(*c.document, library, file);
  if (document.components.empty()) return count;
  const auto ports = [&](const bondgraph::Component& c) {
    return diagram::componentPorts(c, library, file);
  };
  diagram::applyArrangement(diagram::arrange(document, ports), document);
  return count + 1;
}

}  // namespace

int runArrange(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.empty()) {
    err << "bondsim-cli: arrange needs at least one FILE (.bgm or .bgc)\n";
    return 2;
  }
  for (const auto& a : args) {
    const std::string ext = std::filesystem::path(a).extension().string();
    if (ext != ".bgm" && ext != ".bgc") {
      err << "bondsim-cli: arrange takes .bgm and .bgc files, not '" << a << "'\n";
      return 2;
    }
  }
  int failures = 0;
  for (const auto& file : args) {
    try {
      int documents = 0;
      if (std::filesystem::path(file).extension() == ".bgm") {
        bondgraph::Model model = bondgraph::readModelFile(file);
        const bondgraph::Library library = bondgraph::Library::forModel(model);
        documents = arrangeAll(model.root, library, model.sourceFile);
        bondgraph::writeModelFile(model, file);
      } else {
        bondgraph::ComponentDefinition def = bondgraph::readComponentFile(file);
        // references inside a library component are looked up in its own folder
        const bondgraph::Library library({std::filesystem::absolute(file).parent_path()});
        documents = arrangeAll(def.document, library, def.sourceFile);
        bondgraph::writeComponentFile(def, file);
      }
      out << "arranged " << file << ": " << documents
          << (documents == 1 ? " document\n" : " documents\n");
    } catch (const std::exception& e) {
      err << "bondsim-cli: arrange " << file << ": " << e.what() << "\n";
      ++failures;
    }
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace bondsim::cli
