#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace bondsim::cli {

/// A grid axis of a sweep: a parameter and the values it takes.
struct GridAxis {
  std::string name;            ///< the parameter (NAME or Component.NAME, as for --set)
  std::vector<double> values;  ///< in the order the runs take them
};

/// A parameter drawn at random for each sample: normal(mean, sd) or uniform(lo, hi).
struct RandomParameter {
  std::string name;     ///< the parameter
  bool normal = true;   ///< normal(a, b) when true, else uniform(a, b)
  double a = 0, b = 0;  ///< mean and standard deviation, or the bounds
};

/// One run of a sweep: its id and the parameter values it sets.
struct SweepRun {
  std::string id;                                    ///< e.g. "r0007", unique in the sweep
  std::vector<std::pair<std::string, double>> sets;  ///< NAME, VALUE in --set order
};

/// Reads "NAME=FROM:TO:COUNT" (COUNT evenly spaced values, both ends included) or
/// "NAME=V1,V2,..."; returns an error text naming the argument, or nullopt.
std::optional<std::string> parseGrid(const std::string& text, GridAxis& out);

/// Reads "NAME=normal(MEAN,SD)" or "NAME=uniform(LO,HI)"; returns an error text or nullopt.
std::optional<std::string> parseRandom(const std::string& text, RandomParameter& out);

/// Every combination of the grid values (the first axis varies slowest), each with
/// `samples` draws of the random parameters from a generator seeded with `seed`
/// (samples is 1 without random parameters). Ids are "r" and a 1-based number.
std::vector<SweepRun> expandSweep(const std::vector<GridAxis>& grid,
                                  const std::vector<RandomParameter>& random, int samples,
                                  std::uint64_t seed);

}  // namespace bondsim::cli
