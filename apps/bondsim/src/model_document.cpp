#include "model_document.h"

#include <stdexcept>

#include "bondsim/bondgraph/model_io.h"
#include "bondsim/diagram/component_ports.h"
#include "edit_command.h"

namespace bondsim::modeller {

using bondgraph::Component;
using bondgraph::Document;
using bondgraph::Model;

ModelDocument::ModelDocument(Model model, QObject* parent)
    : QObject(parent), model_(std::move(model)) {}

std::unique_ptr<ModelDocument> ModelDocument::open(const QString& file) {
  return std::make_unique<ModelDocument>(bondgraph::readModelFile(file.toStdString()));
}

std::unique_ptr<ModelDocument> ModelDocument::createEmpty(const std::string& name) {
  Model model;
  model.name = name;
  return std::make_unique<ModelDocument>(std::move(model));
}

void ModelDocument::save(const QString& file) {
  const std::string path = file.toStdString();
  bondgraph::writeModelFile(model_, path);
  if (model_.sourceFile != path) library_.reset();
  model_.sourceFile = path;
  undo_.setClean();
}

const bondgraph::Library& ModelDocument::library() const {
  if (!library_)
    library_ = std::make_unique<bondgraph::Library>(bondgraph::Library::forModel(model_));
  return *library_;
}

const Document* ModelDocument::document(const DocumentPath& path, bool* readOnly) const {
  const Document* doc = &model_.root;
  bool inLibrary = false;
  for (const auto& name : path) {
    const Component* c = doc->component(name);
    if (c == nullptr || c->kind != bondgraph::ElementKind::Word) return nullptr;
    if (c->document) {
      doc = c->document.get();
      continue;
    }
    try {
      doc = &library().find(c->reference, model_.sourceFile, c->line, c->name).document;
      inLibrary = true;
    } catch (const std::exception&) {
      return nullptr;
    }
  }
  if (readOnly != nullptr) *readOnly = inLibrary;
  return doc;
}

const Component* ModelDocument::component(const DocumentPath& path) const {
  if (path.empty()) return nullptr;
  const Document* parent = document(DocumentPath(path.begin(), path.end() - 1));
  return parent == nullptr ? nullptr : parent->component(path.back());
}

std::vector<bondgraph::Port> ModelDocument::portsOf(const Component& c) const {
  return diagram::componentPorts(c, library(), model_.sourceFile);
}

Component& ModelDocument::editableComponent(Document& document, const std::string& name) {
  if (Component* c = document.component(name)) return *c;
  throw std::runtime_error("there is no component '" + name + "'");
}

Document& ModelDocument::editableDocument(Model& model, const DocumentPath& path) {
  Document* doc = &model.root;
  for (const auto& name : path) {
    Component* c = &editableComponent(*doc, name);
    if (!c->document)
      throw std::runtime_error("the document of library component '" + c->reference +
                               "' is read-only here: edit " + c->reference + ".bgc");
    doc = c->document.get();
  }
  return *doc;
}

std::optional<std::string> ModelDocument::edit(const QString& text,
                                               const std::function<void(Model&)>& edit) {
  Model after = cloneModel(model_);
  try {
    edit(after);
  } catch (const std::runtime_error& e) {
    return std::string(e.what());
  }
  undo_.push(new EditCommand(this, text, cloneModel(model_), std::move(after)));
  return std::nullopt;
}

void ModelDocument::replaceModel(Model model) {
  model.sourceFile = model_.sourceFile;
  if (model.libraryPaths != model_.libraryPaths) library_.reset();
  model_ = std::move(model);
  Q_EMIT changed();
}

}  // namespace bondsim::modeller
