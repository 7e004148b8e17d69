#include "bondsim/scene/document_validator.h"

#include <map>

#include "bondsim/scene/schema.h"
#include "bondsim/scene/values.h"

namespace bondsim::scene {

namespace {

std::string tag(const Element& e) {
  return "<" + e.name + ">";
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

bool isBodyOrAssembly(const std::string& name) {
  return name == "part" || name == "cuboid" || name == "cylinder" || name == "cone" ||
         name == "sphere" || name == "revolution" || name == "assembly";
}

class Validator {
 public:
  explicit Validator(const Document& doc) : file_(doc.sourceName) {}

  void run(const Element& root) {
    const ElementSpec* spec = Schema::scene().element(root.name, ElementRole::Root);
    if (!spec) {
      fail(root, tag(root) + ": unknown root element (expected " +
                     joinNames(Schema::scene().rootNames()) + ")");
    }
    visit(root, *spec);
  }

 private:
  [[noreturn]] void fail(const Element& e, const std::string& message) const {
    throw SceneError(file_, e.line, message);
  }

  void checkAttributes(const Element& e, const ElementSpec& spec) {
    for (const Attribute& a : e.attributes) {
      const AttributeSpec* as = spec.attribute(a.name);
      if (!as) {
        std::vector<std::string> names;
        for (const auto& s : spec.attributes) names.push_back(s.name);
        fail(e,
             tag(e) + ": unknown attribute '" + a.name + "' (allowed: " + joinNames(names) + ")");
      }
      const std::string problem = as->validate(a.value);
      if (!problem.empty()) fail(e, tag(e) + ": attribute '" + a.name + "': " + problem);
    }
    for (const auto& as : spec.attributes) {
      if (as.required && !e.hasAttribute(as.name))
        fail(e, tag(e) + ": missing required attribute '" + as.name + "'");
    }
  }

  void checkChildren(const Element& e, const ElementSpec& spec) {
    std::map<std::string, int> counts;
    std::size_t lastRank = 0;
    for (std::size_t i = 0; i < e.children.size(); ++i) {
      const Element& c = *e.children[i];
      const ChildRule* rule = spec.child(c.name);
      if (!rule) {
        fail(c, tag(c) + ": element not allowed inside " + tag(e) + " (allowed: " +
                    joinNames(Schema::scene().allowedChildren(e.name, spec.role)) + ")");
      }
      const int n = ++counts[c.name];
      if (rule->maxCount > 0 && n > rule->maxCount) {
        fail(c,
             tag(c) + ": at most " + std::to_string(rule->maxCount) + " allowed inside " + tag(e));
      }
      if (rule->first && i != 0) fail(c, tag(c) + ": must be the first child of " + tag(e));
      if (spec.orderedChildren) {
        const auto rank = static_cast<std::size_t>(rule - spec.children.data());
        if (rank < lastRank) {
          fail(c, tag(c) + ": must come before <" + spec.children[lastRank].name + "> inside " +
                      tag(e));
        }
        lastRank = rank;
      }
    }
  }

  // ids are unique per file; joint and probe names too
  void checkUnique(const Element& e) {
    if (const auto id = parseInteger(e.attributeOr("id", ""))) {
      const auto [it, fresh] = ids_.emplace(*id, &e);
      if (!fresh) {
        fail(e, tag(e) + ": duplicate id " + std::to_string(*id) + " (first used by " +
                    tag(*it->second) + " at line " + std::to_string(it->second->line) + ")");
      }
    }
    if (e.name == "joint" || e.name == "probe") {
      const std::string name = e.attributeOr("name", "");
      const auto [it, fresh] = names_.emplace(name, &e);
      if (!fresh) {
        fail(e, tag(e) + ": duplicate name '" + name + "' (first used by " + tag(*it->second) +
                    " at line " + std::to_string(it->second->line) + ")");
      }
    }
  }

  // assembly and render refs must name a body or assembly above them in the same parent
  void checkRefs(const Element& parent) {
    std::map<long long, const Element*> seen;
    for (const auto& c : parent.children) {
      if (c->name == "assembly" || c->name == "render") {
        const auto refs = parseNumberList(c->attributeOr("ref", ""));
        for (double r : refs.value_or(std::vector<double>{})) {
          const auto id = static_cast<long long>(r);
          if (!seen.count(id)) {
            fail(*c, tag(*c) + ": ref " + std::to_string(id) +
                         " does not name a body or assembly above it in the same " + tag(parent));
          }
        }
      }
      if (isBodyOrAssembly(c->name)) {
        if (const auto id = parseInteger(c->attributeOr("id", ""))) {
          seen.emplace(*id, c.get());
        } else if (const ElementSpec* spec = Schema::scene().element(c->name, ElementRole::Nested);
                   spec && c->hasAttribute("id")) {
          // a bad id is the fault of the body that holds it, not of a later ref to it
          checkAttributes(*c, *spec);
        }
      }
    }
  }

  void visit(const Element& e, const ElementSpec& spec) {
    checkAttributes(e, spec);
    checkChildren(e, spec);
    checkUnique(e);
    checkRefs(e);
    for (const auto& c : e.children) {
      visit(*c, *Schema::scene().element(c->name, ElementRole::Nested));
    }
  }

  std::string file_;
  std::map<long long, const Element*> ids_;
  std::map<std::string, const Element*> names_;
};

}  // namespace

void validateDocument(const Document& doc) {
  if (!doc.root) throw SceneError(doc.sourceName, 0, "empty document");
  Validator(doc).run(*doc.root);
}

}  // namespace bondsim::scene
