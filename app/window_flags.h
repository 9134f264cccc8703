#pragma once
// The --window and --overlap options that `hamilton reconstruct` and `hamilton run` share.

#include <CLI/CLI.hpp>

#include "reconstruct/windowed_reconstruct.h"

namespace hamilton::app {

// Adds --window (window->window_s) and --overlap (window->overlap_s) to `cmd`.
void AddWindowFlags(CLI::App* cmd, WindowOptions* window);

}  // namespace hamilton::app
