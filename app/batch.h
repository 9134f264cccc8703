#pragma once
// `hamilton batch`: a study of many sessions. Each session runs as its own `hamilton run` process
// (a crash or bad input in one session cannot stop the others), several at once, each with a fair
// share of the machine's threads (HAMILTON_THREADS, core/parallel.h), its output in
// SESSION/results/run.log. A session whose last successful run is newer than every input file is
// not run again. Or, instead of running, a Slurm job-array script: one array task per session.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace hamilton::app {

struct SlurmOptions {
  int cpus_per_task = 2;
  int mem_mb = 0;             // per task; 0: estimated from the largest session's input files
  int time_min = 60;          // per task
  std::string partition;      // empty: the cluster's default
  std::string Check() const;  // empty when valid, else what is wrong
};

struct BatchOptions {
  std::vector<std::filesystem::path> inputs;  // session folders, or study folders holding them
  int jobs = 0;                            // sessions at once; 0: min(sessions, hardware threads)
  bool force = false;                      // run sessions that are up to date too
  std::vector<std::string> run_arguments;  // passed to every `hamilton run`
  std::string Check() const;
};

struct BatchSessionResult {
  std::filesystem::path dir;
  enum class Status { kDone, kUpToDate, kFailed } status = Status::kFailed;
  int exit_code = 0;     // the run's exit status (128 + signal when it was killed)
  double seconds = 0.0;  // wall time of the run
  std::string message;   // for a failure: the log's last line (the error hamilton printed)
};

struct BatchSummary {
  std::vector<BatchSessionResult> sessions;  // in the order of FindSessions
  int done = 0, up_to_date = 0, failed = 0;
  int jobs = 0, threads_per_job = 0;
  double seconds = 0.0;
};

// The sessions named by `inputs`: a folder with a session.toml is a session; any other folder is a
// study, whose subfolders with a session.toml are its sessions (sorted by name). InputError for a
// path that is neither, or a study with no session, naming it.
std::vector<std::filesystem::path> FindSessions(const std::vector<std::filesystem::path>& inputs);

// True when SESSION/results/batch.done exists and no file of the session outside results/ and
// truth/ is newer than it.
bool SessionUpToDate(const std::filesystem::path& session);

// Runs `program run SESSION run_arguments...` for every session, options.jobs at a time.
// `on_finished` (optional) is called from this thread as each session ends.
BatchSummary RunBatch(const BatchOptions& options, const std::filesystem::path& program,
                      const std::function<void(const BatchSessionResult&)>& on_finished = {});

// A bash script for `sbatch`: a job array with one task per session, each running
// `program run SESSION run_arguments...` with SlurmOptions' resources; task logs in log_dir.
std::string SlurmArrayScript(const std::vector<std::filesystem::path>& sessions,
                             const std::filesystem::path& program,
                             const std::vector<std::string>& run_arguments,
                             const SlurmOptions& options, const std::filesystem::path& log_dir);

}  // namespace hamilton::app
