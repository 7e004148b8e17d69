// the causal strokes of every model under models/ obey the bond-graph causality rules: one end
// of each bond imposes the effort; sources, storage elements (integral causality, or derivative
// where index reduction found it), junctions, TF and GY each as the rules of sequential
// causality assignment require
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "robotino_run.h"

namespace bondsim::models::test {
namespace {

namespace fs = std::filesystem;
using bondgraph::ElementKind;

std::vector<fs::path> modelFiles() {
  std::vector<fs::path> out;
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(BONDSIM_SOURCE_DIR) / "models")) {
    if (entry.is_regular_file() && entry.path().extension() == ".bgm") out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string where(const dae::PortCausality& c) {
  return c.component + "." + c.port + "[" + std::to_string(c.element) + "]";
}

void expectCausalRules(const dae::ModelInfo& info) {
  std::map<std::size_t, std::vector<const dae::PortCausality*>> byBond;
  std::map<std::string, std::vector<const dae::PortCausality*>> byComponent;
  for (const auto& c : info.causality) {
    byBond[c.bond].push_back(&c);
    if (c.kind != ElementKind::Word) byComponent[c.component].push_back(&c);
    const bool derivative =
        std::find(info.derivativeCausality.begin(), info.derivativeCausality.end(), c.component) !=
        info.derivativeCausality.end();
    switch (c.kind) {
      case ElementKind::SE:
        EXPECT_FALSE(c.effortIn) << where(c) << ": an effort source imposes its effort";
        break;
      case ElementKind::SF:
        EXPECT_TRUE(c.effortIn) << where(c) << ": a flow source receives the effort";
        break;
      case ElementKind::C:
        EXPECT_EQ(c.derivative, derivative) << where(c);
        EXPECT_EQ(c.effortIn, derivative) << where(c) << ": C in integral causality imposes e";
        break;
      case ElementKind::I:
        EXPECT_EQ(c.derivative, derivative) << where(c);
        EXPECT_EQ(c.effortIn, !derivative) << where(c) << ": I in integral causality gets e";
        break;
      default:
        EXPECT_FALSE(c.derivative) << where(c);
        break;
    }
  }
  // the two elementary ends of a bond: exactly one imposes the effort
  for (const auto& [bond, ends] : byBond) {
    std::vector<const dae::PortCausality*> elementary;
    for (const auto* c : ends) {
      if (c->kind != ElementKind::Word) elementary.push_back(c);
    }
    ASSERT_EQ(elementary.size(), 2u) << "bond " << bond;
    EXPECT_NE(elementary[0]->effortIn, elementary[1]->effortIn)
        << where(*elementary[0]) << " and " << where(*elementary[1]);
  }
  for (const auto& [component, ports] : byComponent) {
    const ElementKind kind = ports.front()->kind;
    const auto effortsIn = std::count_if(ports.begin(), ports.end(),
                                         [](const dae::PortCausality* c) { return c->effortIn; });
    const auto n = static_cast<long>(ports.size());
    if (kind == ElementKind::ZeroJunction) {
      EXPECT_EQ(effortsIn, 1) << component << ": one bond sets the common effort";
    } else if (kind == ElementKind::OneJunction) {
      EXPECT_EQ(effortsIn, n - 1) << component << ": one bond sets the common flow";
    } else if (kind == ElementKind::TF) {
      EXPECT_EQ(effortsIn, 1) << component << ": the effort passes through";
    } else if (kind == ElementKind::GY) {
      EXPECT_TRUE(effortsIn == 0 || effortsIn == 2) << component << ": both ports alike";
    }
  }
}

TEST(Causality, EveryModelObeysTheCausalRules) {
  const auto files = modelFiles();
  ASSERT_GE(files.size(), 10u);
  std::size_t checked = 0, bonds = 0;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const LoadedModel loaded = loadModel(file);
    const dae::CompiledModel compiled = compileLoaded(loaded, true);
    expectCausalRules(compiled.info());
    ++checked;
    bonds += compiled.info().causality.size();
  }
  EXPECT_GT(bonds, 500u) << checked << " models";
}

dae::PortCausality find(const dae::ModelInfo& info, const std::string& component,
                        const std::string& port, int element = 0) {
  for (const auto& c : info.causality) {
    if (c.component == component && c.port == port && c.element == element) return c;
  }
  ADD_FAILURE() << "no causality for " << component << "." << port << "[" << element << "]";
  return {};
}

TEST(Causality, TheRlcSeriesCircuitHasTheTextbookStrokes) {
  // SE -> 1 <- R, I, C: the inductor sets the common flow; R and C answer with efforts
  const auto info =
      compileLoaded(loadModel(fs::path(BONDSIM_SOURCE_DIR) / "models/examples/rlc.bgm"), true)
          .info();
  for (const auto& c : info.causality) {
    if (c.kind == ElementKind::OneJunction) continue;
    SCOPED_TRACE(where(c));
    if (c.kind == ElementKind::SE || c.kind == ElementKind::C || c.kind == ElementKind::R) {
      EXPECT_FALSE(c.effortIn);
    } else if (c.kind == ElementKind::I) {
      EXPECT_TRUE(c.effortIn);
    }
  }
}

TEST(Causality, TheRigidGearPutsOneInertiaInDerivativeCausality) {
  const auto file =
      fs::path(BONDSIM_SOURCE_DIR) / "models/examples/derivative_causality/" / "rigid_gear.bgm";
  const auto info = compileLoaded(loadModel(file), true).info();
  ASSERT_EQ(info.derivativeCausality.size(), 1u);
  const std::string dependent = info.derivativeCausality.front();
  const std::string free = dependent == "Load" ? "Motor" : "Load";
  EXPECT_TRUE(find(info, dependent, "p").derivative);
  EXPECT_FALSE(find(info, dependent, "p").effortIn);  // it gets its flow from the gear
  EXPECT_FALSE(find(info, free, "p").derivative);
  EXPECT_TRUE(find(info, free, "p").effortIn);
}

TEST(Causality, WordModelPortsCarryTheEffortsDirection) {
  // Forces holds two effort sources behind its vector port `out`; Osc's port `drive` receives
  // both efforts from outside, and Forces.out sends them out
  const auto file = fs::path(BONDSIM_SOURCE_DIR) / "models/examples/hierarchical_vector.bgm";
  const auto info = compileLoaded(loadModel(file), true).info();
  for (int i = 0; i < 2; ++i) {
    EXPECT_FALSE(find(info, "Forces", "out", i).effortIn) << i;
    EXPECT_TRUE(find(info, "Osc", "drive", i).effortIn) << i;
    EXPECT_EQ(find(info, "Forces", "out", i).bond, find(info, "Osc", "drive", i).bond);
  }
}

}  // namespace
}  // namespace bondsim::models::test
