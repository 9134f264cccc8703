#include "app/window_flags.h"

namespace hamilton::app {

void AddWindowFlags(CLI::App* cmd, WindowOptions* window) {
  cmd->add_option("--window", window->window_s,
                  "takes longer than this (seconds) are reconstructed window by window in bounded\n"
                  "memory, with skeleton.toml's marker set (docs/streaming.md)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--overlap", window->overlap_s,
                  "seconds read before and after each window (tracking and labelling look past\n"
                  "its boundaries)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
}

}  // namespace hamilton::app
