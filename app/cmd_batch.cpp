// hamilton batch SESSION|STUDY... : many sessions, several at once on this machine, or as a Slurm
// job array (--slurm SCRIPT). See app/batch.h.
#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/batch.h"
#include "app/commands.h"
#include "core/io/atomic_file.h"

namespace hamilton::app {

namespace fs = std::filesystem;

namespace {

struct BatchArgs {
  BatchOptions options;
  SlurmOptions slurm;
  fs::path slurm_script;  // write this sbatch script instead of running
};

const char* StatusWord(BatchSessionResult::Status status) {
  switch (status) {
    case BatchSessionResult::Status::kDone:
      return "done";
    case BatchSessionResult::Status::kUpToDate:
      return "up to date";
    case BatchSessionResult::Status::kFailed:
      return "FAILED";
  }
  return "?";
}

void PrintTable(const BatchSummary& summary) {
  std::printf("\n%-40s %-11s %6s %9s  %s\n", "session", "status", "exit", "time (s)",
              "log / error");
  for (const BatchSessionResult& r : summary.sessions) {
    const std::string name = r.dir.filename().string();
    const std::string note = r.status == BatchSessionResult::Status::kFailed ? r.message
                             : r.status == BatchSessionResult::Status::kDone
                                 ? (r.dir / "results/run.log").string()
                                 : "";
    std::printf("%-40s %-11s %6d %9.2f  %s\n", name.c_str(), StatusWord(r.status), r.exit_code,
                r.seconds, note.c_str());
  }
  std::printf(
      "%zu sessions: %d done, %d up to date, %d failed; %d at once, %d threads each, "
      "%.2f s\n",
      summary.sessions.size(), summary.done, summary.up_to_date, summary.failed, summary.jobs,
      summary.threads_per_job, summary.seconds);
}

// 0 when every session ran or was up to date; else 2 when every failure was bad input (exit 2),
// 1 otherwise.
int BatchExitCode(const BatchSummary& summary) {
  int code = 0;
  for (const BatchSessionResult& r : summary.sessions) {
    if (r.status != BatchSessionResult::Status::kFailed) continue;
    if (r.exit_code != 2) return 1;
    code = 2;
  }
  return code;
}

void WriteSlurm(const BatchArgs& args, const fs::path& program) {
  CheckOptions(args.slurm);
  std::vector<fs::path> sessions;
  for (const fs::path& s : FindSessions(args.options.inputs))
    if (args.options.force || !SessionUpToDate(s)) sessions.push_back(s);
  if (sessions.empty()) {
    std::printf("every session is up to date: no script written (--force runs them all)\n");
    return;
  }
  const fs::path script = fs::absolute(args.slurm_script);
  const std::string text = SlurmArrayScript(sessions, program, args.options.run_arguments,
                                            args.slurm, script.parent_path());
  WriteFileAtomically(script, [&](std::ostream& out) { out << text; });
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
  std::printf("wrote %s: a job array of %zu sessions; submit with `sbatch %s`\n",
              script.string().c_str(), sessions.size(), script.string().c_str());
}

void Batch(const BatchArgs& args) {
  CheckOptions(args.options);
  const fs::path program = fs::read_symlink("/proc/self/exe");
  if (!args.slurm_script.empty()) return WriteSlurm(args, program);
  const BatchSummary summary = RunBatch(args.options, program, [](const BatchSessionResult& r) {
    if (r.status == BatchSessionResult::Status::kUpToDate) return;
    std::printf("%-10s %s (%.2f s)\n", StatusWord(r.status), r.dir.string().c_str(), r.seconds);
    std::fflush(stdout);
  });
  PrintTable(summary);
  std::fflush(stdout);
  if (const int code = BatchExitCode(summary); code != 0) std::exit(code);
}

}  // namespace

void RegisterBatch(CLI::App& app) {
  auto args = std::make_shared<BatchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "batch",
      "Run `hamilton run` on many sessions: each SESSION folder (with a session.toml), or every\n"
      "session in a STUDY folder. Sessions run as separate processes, --jobs at a time, each with\n"
      "an equal share of the threads; one that fails is reported and the others finish. Output\n"
      "goes to SESSION/results/run.log; a session whose last run is newer than all its inputs is\n"
      "skipped. With --slurm SCRIPT, write an sbatch job-array script (one task per session)\n"
      "instead. Exit status: 0 all done, 2 some failed on bad input, 1 some failed otherwise.");
  cmd->add_option("SESSION", args->options.inputs, "session or study folders")->required();
  cmd->add_option("-j,--jobs", args->options.jobs,
                  "sessions at once (0: as many as there are hardware threads)")
      ->capture_default_str();
  cmd->add_flag("--force", args->options.force, "run sessions that are up to date too");
  cmd->add_flag(
      "--keep-rig", [args](std::int64_t) { args->options.run_arguments.push_back("--keep-rig"); },
      "passed to `hamilton run`: use each session's rig.toml instead of calibrating again");
  cmd->add_option("--slurm", args->slurm_script,
                  "write this sbatch script (a job array) instead of running the sessions");
  cmd->add_option("--slurm-cpus", args->slurm.cpus_per_task, "CPUs per array task")
      ->capture_default_str();
  cmd->add_option("--slurm-mem-mb", args->slurm.mem_mb,
                  "memory per array task in MB (0: estimated from the largest session)")
      ->capture_default_str();
  cmd->add_option("--slurm-time-min", args->slurm.time_min, "time limit per array task, minutes")
      ->capture_default_str();
  cmd->add_option("--slurm-partition", args->slurm.partition, "partition (default: the cluster's)");
  cmd->callback([args] { Batch(*args); });
}

}  // namespace hamilton::app
