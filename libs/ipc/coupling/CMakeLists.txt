# bondsim::coupling: a compiled model run against a viewer (ipc block binding, frame grid, the
# per-row frame-out / reply-in step); shared by bondsim-cli and the modeller, no Qt
bondsim_add_library(coupling
  SOURCES
    src/frame_grid.cpp
    src/reply_delay.cpp
    src/viewer_binding.cpp
    src/viewer_coupling.cpp
  PUBLIC_DEPS bondsim::ipc bondsim::dae bondsim::bondgraph)
