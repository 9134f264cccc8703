// hamilton evaluate DIR [--json]: compares DIR's results with DIR/truth.
#include <filesystem>
#include <iostream>

#include "app/commands.h"
#include "synthetic/evaluation/evaluation.h"

namespace hamilton::app {

void RegisterEvaluate(CLI::App& app) {
  struct Args {
    std::filesystem::path dir;
    bool json = false;
    EvaluationOptions options;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate",
      "Compare a session's results (rig.toml, results/markers.c3d, results/joints.csv) with its\n"
      "truth/ folder and print calibration, reconstruction and solve accuracy and the timing.");
  cmd->add_option("DIR", args->dir, "session folder with a truth/ folder")->required();
  cmd->add_flag("--json", args->json, "print one JSON object (null where a stage did not run)");
  cmd->add_option("--label-gate-mm", args->options.label_gate_m,
                  "distance within which a labelled sample counts as right (metres internally)")
      ->transform([](std::string s) { return std::to_string(std::stod(s) / 1000.0); })
      ->default_str("10");
  cmd->callback([args] {
    const SessionEvaluation evaluation = EvaluateSessionDir(args->dir, args->options);
    std::cout << (args->json ? EvaluationToJson(evaluation) : EvaluationToTable(evaluation));
  });
}

}  // namespace hamilton::app
