#include "hierarchy_walk.h"

#include <bondsim/bondgraph/connection_rules.h>

#include <algorithm>
#include <map>
#include <set>

namespace bondsim::dae::compiler {

using bondgraph::Component;
using bondgraph::Document;
using bondgraph::ElementKind;
using bondgraph::PortKind;
using bondgraph::PortSpec;
using bondgraph::PowerDirection;

namespace {

std::string join(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "." + name;
}

std::vector<PortSpec> specs(const std::vector<bondgraph::Port>& ports) {
  std::vector<PortSpec> out;
  for (const auto& p : ports) out.push_back(p.spec);
  return out;
}

// a document port seen from inside: the word model's port reversed
PortSpec reversed(PortSpec spec) {
  if (spec.kind == PortKind::Power) {
    spec.direction =
        spec.direction == PowerDirection::In ? PowerDirection::Out : PowerDirection::In;
  } else {
    spec.kind = spec.kind == PortKind::SignalIn ? PortKind::SignalOut : PortKind::SignalIn;
  }
  return spec;
}

const char* directionName(PowerDirection d) {
  return d == PowerDirection::In ? "in" : "out";
}

struct End {
  std::vector<int> nodes;
  PortSpec effective;
  std::string component;
  bool inside = false;
};

class Walker {
 public:
  Walker(const bondgraph::Model& model, const CompileOptions& options)
      : model_(model), options_(options) {}

  Walk run() {
    const Origin top{model_.sourceFile, 0, ""};
    ParameterScope& root = walk_.scopes.emplace_back(nullptr, "", top);
    for (const auto& p : model_.root.parameters) root.define(p, nullptr, top);
    applyOverrides(root);
    document(model_.root, "", nullptr, root, model_.sourceFile);
    checkTerminals();
    for (const auto& [key, value] : options_.parameterOverrides) {
      (void)value;
      if (!usedOverrides_.count(key)) fail(top, "unknown parameter '" + key + "' in --set");
    }
    for (const auto& key : options_.liveParameters) {
      if (!usedLive_.count(key)) fail(top, "unknown live parameter '" + key + "'");
    }
    return std::move(walk_);
  }

 private:
  void applyOverrides(ParameterScope& scope) {
    for (const auto& name : scope.names()) {
      const std::string key = join(scope.path(), name);
      const auto& live = options_.liveParameters;
      if (std::find(live.begin(), live.end(), key) != live.end()) {
        scope.makeLive(name, liveSlotName(key));
        usedLive_.insert(key);
      }
      auto it = options_.parameterOverrides.find(key);
      if (it == options_.parameterOverrides.end()) continue;
      scope.fix(name, it->second);
      usedOverrides_.insert(key);
    }
  }

  void addTerminals(const std::string& path, const std::vector<PortSpec>& ports,
                    ElementInstance* owner, const Origin& origin) {
    for (const auto& port : ports) {
      for (int i = 0; i < port.dimension; ++i) {
        terminalIndex_[path + "|" + port.name + "|" + std::to_string(i)] =
            static_cast<int>(walk_.terminals.size());
        walk_.terminals.push_back({path, &port, i, owner, {}, {}, origin});
      }
    }
    portsOf_[path] = &ports;
  }

  const Document& libraryDocument(const Component& c, const Origin& origin,
                                  std::vector<PortSpec>& ports, std::string& file) {
    if (!options_.resolver) fail(origin, "no library to look up '" + c.reference + "'");
    for (std::size_t i = 0; i < chain_.size(); ++i) {
      if (chain_[i] != c.reference) continue;
      std::string text;
      for (std::size_t j = i; j < chain_.size(); ++j) text += chain_[j] + " -> ";
      fail(origin,
           "library component '" + c.reference + "' contains itself: " + text + c.reference);
    }
    const bondgraph::ComponentDefinition& def = options_.resolver(c.reference, c);
    ports = specs(def.ports);
    for (const auto& p : c.ports) {
      const PortSpec* d = nullptr;
      for (const auto& q : ports) d = q.name == p.spec.name ? &q : d;
      if (d == nullptr)
        fail(origin, "port '" + p.spec.name + "' is not a port of '" + c.reference + "'");
      if (d->kind != p.spec.kind || d->dimension != p.spec.dimension ||
          (d->kind == PortKind::Power && d->direction != p.spec.direction)) {
        fail(origin, "port '" + p.spec.name + "' does not match its definition in '" + c.reference +
                         "' (dimension " + std::to_string(p.spec.dimension) + " here, " +
                         std::to_string(d->dimension) + " there)");
      }
    }
    file = def.sourceFile;
    return def.document;
  }

  void wordModel(const Component& c, const std::string& path, const Origin& origin,
                 ParameterScope& outer) {
    std::vector<PortSpec>& ports = walk_.wordPorts.emplace_back();
    std::string file = origin.file;
    const Document* inner = nullptr;
    if (!c.reference.empty()) {
      inner = &libraryDocument(c, origin, ports, file);
    } else {
      if (!c.document) fail(origin, "word model has neither a document nor a reference");
      ports = specs(c.ports);
      inner = c.document.get();
    }
    addTerminals(path, ports, nullptr, origin);
    ParameterScope& scope = walk_.scopes.emplace_back(&outer, path, origin);
    const Origin innerOrigin{file, 0, path};
    for (const auto& p : inner->parameters) scope.define(p, nullptr, innerOrigin);
    for (const auto& p : c.parameters) scope.define(p, &outer, origin);
    applyOverrides(scope);
    if (!c.reference.empty()) chain_.push_back(c.reference);
    document(*inner, path, &ports, scope, file);
    if (!c.reference.empty()) chain_.pop_back();
  }

  void element(const Component& c, const std::string& path, const Origin& origin,
               ParameterScope& outer) {
    ElementInstance& el = walk_.elements.emplace_back();
    el.path = path;
    el.component = &c;
    el.ports = bondgraph::hasDeclaredPorts(c.kind) ? specs(c.ports) : bondgraph::fixedPorts(c.kind);
    if (!bondgraph::hasDeclaredPorts(c.kind)) {
      for (const auto& p : specs(c.ports)) el.ports.push_back(p);
    }
    el.origin = origin;
    ParameterScope& scope = walk_.scopes.emplace_back(&outer, path, origin);
    for (const auto& p : c.parameters) scope.define(p, nullptr, origin);
    applyOverrides(scope);
    el.scope = &scope;
    for (const auto& port : el.ports) {
      if (port.kind == PortKind::Power) {
        el.bonds[port.name].resize(port.dimension);
      } else {
        el.signals[port.name].resize(port.dimension);
      }
    }
    addTerminals(path, el.ports, &el, origin);
  }

  void document(const Document& doc, const std::string& prefix,
                const std::vector<PortSpec>* ownerPorts, ParameterScope& scope,
                const std::string& file) {
    std::set<std::string> seen;
    for (const Component& c : doc.components) {
      const std::string path = join(prefix, c.name);
      const Origin origin{file, c.line, path};
      if (c.name.empty()) fail({file, c.line, prefix}, "a component has no name");
      if (!seen.insert(c.name).second) fail(origin, "duplicate component name '" + c.name + "'");
      if (c.kind == ElementKind::Word) {
        wordModel(c, path, origin, scope);
      } else {
        element(c, path, origin, scope);
      }
    }
    for (const auto& b : doc.bonds) connect(b, true, prefix, ownerPorts, file);
    for (const auto& s : doc.signals) connect(s, false, prefix, ownerPorts, file);
  }

  End resolve(const bondgraph::EndPoint& p, const std::string& prefix,
              const std::vector<PortSpec>* ownerPorts, const Origin& origin) {
    End end;
    const std::vector<PortSpec>* ports = ownerPorts;
    std::string path = prefix;
    if (p.component.empty()) {
      if (ownerPorts == nullptr) fail(origin, "the top document has no port '" + p.port + "'");
      end.inside = true;
    } else {
      path = join(prefix, p.component);
      // every component of doc was walked before its connections
      const auto known = portsOf_.find(path);
      if (known == portsOf_.end()) {
        fail(origin, "connection names unknown component '" + p.component + "'");
      }
      ports = known->second;
      end.component = p.component;
    }
    const PortSpec* spec = nullptr;
    for (const auto& q : *ports) spec = q.name == p.port ? &q : spec;
    if (spec == nullptr) {
      fail(origin,
           (p.component.empty() ? "no document port '" + p.port + "'"
                                : "component '" + p.component + "' has no port '" + p.port + "'"));
    }
    end.effective = end.inside ? reversed(*spec) : *spec;
    const std::string base = path + "|" + p.port + "|";
    if (p.index >= 0) {
      if (p.index >= spec->dimension) {
        fail(origin, "port '" + bondgraph::PortRef{end.component, spec}.label() +
                         "' has no element " + std::to_string(p.index) + " (dimension " +
                         std::to_string(spec->dimension) + ")");
      }
      end.nodes.push_back(terminalIndex_.at(base + std::to_string(p.index)));
      end.effective.dimension = 1;
      end.effective.name += "[" + std::to_string(p.index) + "]";
    } else {
      for (int i = 0; i < spec->dimension; ++i)
        end.nodes.push_back(terminalIndex_.at(base + std::to_string(i)));
    }
    return end;
  }

  void connect(const bondgraph::Connection& conn, bool power, const std::string& prefix,
               const std::vector<PortSpec>* ownerPorts, const std::string& file) {
    const Origin origin{file, conn.line, prefix};
    const End from = resolve(conn.from, prefix, ownerPorts, origin);
    const End to = resolve(conn.to, prefix, ownerPorts, origin);
    const bondgraph::PortRef a{from.component, &from.effective};
    const bondgraph::PortRef b{to.component, &to.effective};
    if (power != (from.effective.kind == PortKind::Power)) {
      fail(origin, std::string(power ? "a bond" : "a signal line") + " cannot start at " +
                       bondgraph::toString(from.effective.kind) + " port '" + a.label() + "'");
    }
    if (auto error = bondgraph::connectionError(a, b)) fail(origin, *error);
    if (power && (from.effective.direction != PowerDirection::Out ||
                  to.effective.direction != PowerDirection::In)) {
      fail(origin, "power directions clash: bond from '" + a.label() + "' (" +
                       directionName(from.effective.direction) + ") to '" + b.label() + "' (" +
                       directionName(to.effective.direction) + ")");
    }
    for (std::size_t k = 0; k < from.nodes.size(); ++k) {
      const int edge = static_cast<int>(walk_.edges.size());
      walk_.edges.push_back({from.nodes[k], to.nodes[k]});
      Terminal& f = walk_.terminals[from.nodes[k]];
      Terminal& t = walk_.terminals[to.nodes[k]];
      (from.inside ? f.inside : f.outside).push_back(edge);
      (to.inside ? t.inside : t.outside).push_back(edge);
    }
  }

  void checkTerminals() const {
    for (const Terminal& t : walk_.terminals) {
      const std::string what = "port '" + t.port->name + "' element " + std::to_string(t.element);
      const auto check = [&](std::size_t n, const char* where) {
        if (n == 1) return;
        fail(t.origin,
             what +
                 (n == 0 ? " is not connected" : " is connected " + std::to_string(n) + " times") +
                 where);
      };
      check(t.outside.size(), "");
      if (t.owner == nullptr) check(t.inside.size(), " inside");
    }
  }

  const bondgraph::Model& model_;
  const CompileOptions& options_;
  Walk walk_;
  std::map<std::string, int> terminalIndex_;
  std::map<std::string, const std::vector<PortSpec>*> portsOf_;
  std::set<std::string> usedOverrides_;
  std::set<std::string> usedLive_;
  std::vector<std::string> chain_;
};

}  // namespace

Walk walkHierarchy(const bondgraph::Model& model, const CompileOptions& options) {
  return Walker(model, options).run();
}

}  // namespace bondsim::dae::compiler
