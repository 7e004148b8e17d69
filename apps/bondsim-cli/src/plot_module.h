#pragma once

// the plot module: a shared object that bondsim-cli loads only when a command draws a PNG, so
// that no Qt library is loaded at start (`ldd bondsim-cli` names none). Its one entry point:

/// The module's symbol, looked up with dlsym.
#define BONDSIM_CLI_PLOT_SYMBOL "bondsim_cli_save_plot_png"

extern "C" {
/// Draws `plot` (a const bondsim::ui::PlotData*) offscreen as a `width` x `height` PNG into
/// `file`. Returns an empty string, or the error text (valid until the next call).
using BondsimCliSavePlotPng = const char* (*)(const void* plot, int width, int height,
                                              const char* file);
}
