// energy accounting (docs/energy.md): on every model under models/ the balance residual
// stored - supplied + dissipated stays within 1e-6 of the energy that flows through; a TF with the
// wrong modulus on one side breaks it and is named; stored energies against their closed forms
#include <bondsim/bondgraph/model_io.h>
#include <bondsim/dae/energy_balance.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>

#include "energy_run.h"

namespace bondsim::dae::test {
namespace {

namespace fs = std::filesystem;

const fs::path kModels = fs::path(BONDSIM_SOURCE_DIR) / "models";

// the models that are legitimately left out, with the reason
const std::map<std::string, std::string> kExcluded = {
    {"robotino/robotino_reference.bgm",
     "signal blocks alone (the reference trajectory): no power bond, so no energy flows"},
};

double maxAbs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

TEST(EnergyBalance, EveryModelUnderModelsBalancesWithin1e6OfItsThroughput) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(kModels)) {
    if (entry.is_regular_file() && entry.path().extension() == ".bgm")
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 15u) << "the models folder lost its examples";
  std::size_t excludedSeen = 0;
  for (const fs::path& file : files) {
    const std::string name = fs::relative(file, kModels).generic_string();
    SCOPED_TRACE(name);
    const EnergyRun run = runWithEnergy(file);
    ASSERT_FALSE(run.time.empty());
    const bool hasBonds =
        std::any_of(run.info.energy.begin(), run.info.energy.end(),
                    [](const EnergyColumn& c) { return c.role == EnergyRole::BondFlow; });
    if (const auto it = kExcluded.find(name); it != kExcluded.end()) {
      ++excludedSeen;
      EXPECT_FALSE(hasBonds) << "excluded as '" << it->second << "' but it has power bonds";
      continue;
    }
    ASSERT_TRUE(hasBonds) << "a model without bonds must be listed in kExcluded with a reason";
    const std::vector<double> residual = run.column("energy.residual");
    const std::vector<double> throughput = run.column("energy.throughput");
    ASSERT_GT(throughput.back(), 0.0);
    for (std::size_t r = 0; r < run.time.size(); ++r) {
      ASSERT_LE(std::abs(residual[r]), 1e-6 * throughput.back())
          << "at t = " << run.time[r] << " of " << throughput.back() << " J";
    }
    const EnergyBalance balance = energyBalance(run.info.energy, run.energy.back());
    EXPECT_LE(balance.relative(), 1e-6) << describeBalance(balance);
    EXPECT_TRUE(balance.nonConservative.empty()) << describeBalance(balance);
    // the books: what went in is stored or dissipated
    EXPECT_NEAR(balance.supplied, balance.stored + balance.dissipated, 1e-6 * balance.throughput);
  }
  EXPECT_EQ(excludedSeen, kExcluded.size()) << "an excluded model is no longer under models/";
}

TEST(EnergyBalance, ATransformerWithTheWrongModulusOnOneSideIsNamed) {
  // e1 = 2 e2 but f2 = 2.5 f1: T gives out 1.25 times the power it takes in
  const EnergyRun run =
      runWithEnergy(fs::path(BONDSIM_SOURCE_DIR) / "tests/dae/data" / "malformed_energy_tf.bgm");
  const EnergyBalance balance = energyBalance(run.info.energy, run.energy.back());
  EXPECT_GT(balance.relative(), 0.05) << describeBalance(balance);
  ASSERT_EQ(balance.nonConservative.size(), 1u) << describeBalance(balance);
  EXPECT_EQ(balance.nonConservative[0].component, "T");
  // its power in is e1 f1 - e2 f2 = -0.25 e1 f1: a quarter of what the source supplies, made
  EXPECT_NEAR(balance.nonConservative[0].net, -0.25 * balance.supplied, 1e-6 * balance.supplied);
  EXPECT_NEAR(balance.residual, -balance.nonConservative[0].net, 1e-9 * balance.throughput);
  const std::string text = describeBalance(balance);
  EXPECT_NE(text.find("T does not conserve power: -"), std::string::npos) << text;
  EXPECT_NE(text.find(" J went into it of "), std::string::npos) << text;
}

TEST(EnergyBalance, TheRlcStoresWhatItsOwnStateColumnsSay) {
  // q^2 / 2C in the capacitor and L i^2 / 2 in the inductor, both 0 at the start
  const EnergyRun run = runWithEnergy(kModels / "examples/rlc.bgm");
  const double cap = 1e-4, inductance = 0.01, resistance = 10.0;
  const auto q = run.column("q"), i = run.column("i");
  const auto capacitor = run.column("C1.E_stored"), inductor = run.column("L1.E_stored");
  const auto dissipated = run.column("R1.E_diss"), supplied = run.column("U.E_supplied");
  const double scale = std::max(maxAbs(capacitor), maxAbs(inductor));
  ASSERT_GT(scale, 1e-5);  // 0.5 C U0^2 = 5e-5 J at the end
  const auto resistorPower = run.column("R1.P");
  double resistorIntegral = 0.0;
  for (std::size_t r = 0; r < run.time.size(); ++r) {
    // the power into the resistor is R i^2: positive, by the half arrow J.r -> R1.p
    EXPECT_NEAR(resistorPower[r], resistance * i[r] * i[r], 1e-12) << run.time[r];
    EXPECT_NEAR(capacitor[r], q[r] * q[r] / (2.0 * cap), 1e-5 * scale) << run.time[r];
    EXPECT_NEAR(inductor[r], 0.5 * inductance * i[r] * i[r], 1e-5 * scale) << run.time[r];
    if (r > 0) {
      const double h = run.time[r] - run.time[r - 1];
      resistorIntegral += 0.5 * h * resistance * (i[r] * i[r] + i[r - 1] * i[r - 1]);
    }
  }
  // R i^2 by the trapezoidal rule on the 5e-5 s grid
  EXPECT_NEAR(dissipated.back(), resistorIntegral, 1e-3 * resistorIntegral);
  // a step of U0 = 1 V charges the capacitor to C U0^2 / 2 and dissipates as much
  EXPECT_NEAR(supplied.back(), cap * 1.0 * 1.0, 1e-3 * cap);
  EXPECT_NEAR(dissipated.back(), 0.5 * cap, 1e-3 * cap);
}

TEST(EnergyBalance, TheMassSpringDamperStoresWhatItsOwnStateColumnsSay) {
  // k x^2 / 2 in the spring and m v^2 / 2 in the mass
  const EnergyRun run = runWithEnergy(kModels / "examples/mass_spring_damper.bgm");
  const double m = 1.0, k = 40.0;
  const auto x = run.column("x"), v = run.column("v");
  const auto spring = run.column("Spring.E_stored"), mass = run.column("Mass.E_stored");
  const auto power = run.column("Mass.P");
  const double scale = std::max(maxAbs(spring), maxAbs(mass));
  ASSERT_GT(scale, 1.0);
  for (std::size_t r = 0; r < run.time.size(); ++r) {
    EXPECT_NEAR(spring[r], 0.5 * k * x[r] * x[r], 1e-5 * scale) << run.time[r];
    EXPECT_NEAR(mass[r], 0.5 * m * v[r] * v[r], 1e-5 * scale) << run.time[r];
  }
  // the force of 10 N settles at x = F0 / k: C stores F0^2 / 2k = 1.25 J, the mass comes to rest
  EXPECT_NEAR(spring.back(), 1.25, 1e-3);
  EXPECT_NEAR(mass.back(), 0.0, 1e-3);
  EXPECT_LT(maxAbs({power.back()}), 1e-2);
}

TEST(EnergyBalance, ARowOfTheWrongLengthIsRefusedWithBothCounts) {
  const std::vector<EnergyColumn> columns(3);
  try {
    energyBalance(columns, {1.0, 2.0});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "energy row has 2 values for 3 columns");
  }
}

TEST(EnergyBalance, WithoutTheOptionTheModelHasNoEnergyColumns) {
  const bondgraph::Model model = bondgraph::readModelFile(kModels / "examples/rlc.bgm");
  const CompiledModel compiled = compileModel(model);
  EXPECT_TRUE(compiled.info().energy.empty());
  simulate(compiled, solverOptionsFor(model), [](const OutputRow& row) {
    EXPECT_TRUE(row.energy.empty());
    return false;
  });
}

}  // namespace
}  // namespace bondsim::dae::test
