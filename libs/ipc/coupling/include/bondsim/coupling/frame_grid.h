#pragma once

namespace bondsim::coupling {

/// True when `t` is a whole multiple of `h` (relative 1e-9) or the end time `end` (all s).
bool onOutputGrid(double t, double h, double end);

/// The coarsest time grid (s) holding both the output grid `h` (s) and the frame grid 1 / `fps`,
/// so that a connected run outputs at every frame time and every output time. Throws
/// std::runtime_error naming both intervals when they have no common grid.
double commonGrid(double h, double fps);

}  // namespace bondsim::coupling
