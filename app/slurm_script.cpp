// SlurmArrayScript (app/batch.h): the sbatch script of a study, one array task per session.
#include <algorithm>
#include <cstdint>
#include <sstream>

#include "app/batch.h"

namespace hamilton::app {

namespace fs = std::filesystem;

namespace {

// A word for bash inside single quotes ('it'\''s').
std::string Quoted(const std::string& word) {
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Bytes of a session's inputs (everything but results/ and truth/).
std::uintmax_t InputBytes(const fs::path& session) {
  std::uintmax_t bytes = 0;
  std::error_code error;
  for (auto it = fs::recursive_directory_iterator(session, error);
       !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
    const std::string top = it->path().lexically_relative(session).begin()->string();
    if (top == "results" || top == "truth") {
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file()) bytes += it->file_size();
  }
  return bytes;
}

// Memory for one task: the whole take is held in memory today (about 4x its centroid files with
// the trajectories and the solver's workspace), plus the program itself; at least 1 GB.
int EstimatedMemoryMb(const std::vector<fs::path>& sessions) {
  std::uintmax_t largest = 0;
  for (const fs::path& s : sessions) largest = std::max(largest, InputBytes(s));
  return std::max<int>(1024, static_cast<int>(512 + 4 * largest / (1024 * 1024)));
}

}  // namespace

std::string SlurmArrayScript(const std::vector<fs::path>& sessions, const fs::path& program,
                             const std::vector<std::string>& run_arguments,
                             const SlurmOptions& options, const fs::path& log_dir) {
  const int mem_mb = options.mem_mb > 0 ? options.mem_mb : EstimatedMemoryMb(sessions);
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Written by `hamilton batch --slurm`: one array task per session; submit with sbatch.\n"
    << "# Each task runs `hamilton run SESSION`; its exit status is the task's (2: bad input).\n"
    << "#SBATCH --job-name=hamilton-batch\n"
    << "#SBATCH --array=0-" << sessions.size() - 1 << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << options.cpus_per_task << "\n"
    << "#SBATCH --mem=" << mem_mb << "M\n"
    << "#SBATCH --time=" << options.time_min << "\n"
    << "#SBATCH --output=" << (log_dir / "hamilton-%A_%a.out").string() << "\n";
  if (!options.partition.empty()) s << "#SBATCH --partition=" << options.partition << "\n";
  s << "set -u\nSESSIONS=(\n";
  for (const fs::path& session : sessions) s << "  " << Quoted(session.string()) << "\n";
  s << ")\nSESSION=\"${SESSIONS[$SLURM_ARRAY_TASK_ID]}\"\n"
    << "export HAMILTON_THREADS=\"${SLURM_CPUS_PER_TASK:-" << options.cpus_per_task << "}\"\n"
    << "echo \"hamilton batch task $SLURM_ARRAY_TASK_ID: $SESSION\"\n"
    << "mkdir -p \"$SESSION/results\"\n"
    << Quoted(program.string()) << " run \"$SESSION\"";
  for (const std::string& a : run_arguments) s << " " << Quoted(a);
  s << "\nstatus=$?\n"
    << "[ \"$status\" -eq 0 ] && echo done > \"$SESSION/results/batch.done\"\n"
    << "exit \"$status\"\n";
  return s.str();
}

}  // namespace hamilton::app
