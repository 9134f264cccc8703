#include "app/batch.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>

#include "core/error.h"
#include "core/parallel.h"

namespace hamilton::app {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

bool IsSession(const fs::path& dir) { return fs::is_regular_file(dir / "session.toml"); }

fs::path DoneStamp(const fs::path& session) { return session / "results" / "batch.done"; }
fs::path RunLog(const fs::path& session) { return session / "results" / "run.log"; }

// The last non-empty line of a log: the error message hamilton printed before it exited.
std::string LastLine(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \r\t") != std::string::npos) last = line;
  return last;
}

// Starts `program run session arguments...` with its output in the session's run.log and
// HAMILTON_THREADS = threads. Returns the child's pid (InputError when it cannot start).
pid_t StartRun(const fs::path& program, const fs::path& session,
               const std::vector<std::string>& arguments, int threads) {
  fs::create_directories(session / "results");
  std::error_code ignored;
  fs::remove(DoneStamp(session), ignored);
  std::vector<std::string> words = {program.string(), "run", session.string()};
  words.insert(words.end(), arguments.begin(), arguments.end());
  const std::string log = RunLog(session).string();
  const std::string thread_count = std::to_string(threads);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("batch: fork failed");
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      close(fd);
    }
    const int null = open("/dev/null", O_RDONLY);
    if (null >= 0) dup2(null, STDIN_FILENO);
    setenv("HAMILTON_THREADS", thread_count.c_str(), 1);
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

int ExitCode(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

void WriteStamp(const fs::path& session) { std::ofstream(DoneStamp(session)) << "done\n"; }

}  // namespace

std::string SlurmOptions::Check() const {
  if (cpus_per_task < 1) return "slurm cpus_per_task must be at least 1";
  if (mem_mb < 0) return "slurm mem_mb must be positive (0: estimated)";
  if (time_min < 1) return "slurm time_min must be at least 1";
  return "";
}

std::string BatchOptions::Check() const {
  if (inputs.empty()) return "batch needs at least one session or study folder";
  if (jobs < 0) return "jobs must be positive (0: as many as the machine has threads)";
  return "";
}

std::vector<fs::path> FindSessions(const std::vector<fs::path>& inputs) {
  std::vector<fs::path> sessions;
  for (const fs::path& input : inputs) {
    CheckInput(fs::is_directory(input), input.string(), "", "not a session or study folder");
    if (IsSession(input)) {
      sessions.push_back(fs::absolute(input).lexically_normal());
      continue;
    }
    std::vector<fs::path> found;
    for (const fs::directory_entry& entry : fs::directory_iterator(input))
      if (entry.is_directory() && IsSession(entry.path()))
        found.push_back(fs::absolute(entry.path()).lexically_normal());
    CheckInput(!found.empty(), input.string(), "",
               "no session.toml in it nor in any of its subfolders: not a session or a study");
    std::sort(found.begin(), found.end());
    sessions.insert(sessions.end(), found.begin(), found.end());
  }
  std::vector<fs::path> unique;
  for (const fs::path& s : sessions)
    if (std::find(unique.begin(), unique.end(), s) == unique.end()) unique.push_back(s);
  return unique;
}

bool SessionUpToDate(const fs::path& session) {
  std::error_code error;
  const fs::file_time_type done = fs::last_write_time(DoneStamp(session), error);
  if (error) return false;
  for (auto it = fs::recursive_directory_iterator(session, error);
       !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
    const fs::path relative = it->path().lexically_relative(session);
    const std::string top = relative.begin()->string();
    if (top == "results" || top == "truth") {
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file() && it->last_write_time() > done) return false;
  }
  return !error;
}

BatchSummary RunBatch(const BatchOptions& options, const fs::path& program,
                      const std::function<void(const BatchSessionResult&)>& on_finished) {
  BatchSummary summary;
  const std::vector<fs::path> sessions = FindSessions(options.inputs);
  const int threads = DefaultThreadCount();
  summary.jobs =
      options.jobs > 0 ? options.jobs : std::max(1, std::min<int>(threads, sessions.size()));
  summary.threads_per_job = std::max(1, threads / summary.jobs);
  const auto start = Clock::now();
  summary.sessions.resize(sessions.size());
  std::map<pid_t, std::pair<size_t, Clock::time_point>> running;  // pid -> (session, start)
  auto finish = [&](size_t i) {
    if (on_finished) on_finished(summary.sessions[i]);
  };
  size_t next = 0;
  while (next < sessions.size() || !running.empty()) {
    while (next < sessions.size() && static_cast<int>(running.size()) < summary.jobs) {
      const size_t i = next++;
      summary.sessions[i].dir = sessions[i];
      if (!options.force && SessionUpToDate(sessions[i])) {
        summary.sessions[i].status = BatchSessionResult::Status::kUpToDate;
        finish(i);
        continue;
      }
      const pid_t pid =
          StartRun(program, sessions[i], options.run_arguments, summary.threads_per_job);
      running[pid] = {i, Clock::now()};
    }
    if (running.empty()) continue;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const auto [i, started] = it->second;
    running.erase(it);
    BatchSessionResult& result = summary.sessions[i];
    result.seconds = std::chrono::duration<double>(Clock::now() - started).count();
    result.exit_code = ExitCode(status);
    if (result.exit_code == 0) {
      result.status = BatchSessionResult::Status::kDone;
      WriteStamp(sessions[i]);
    } else {
      result.status = BatchSessionResult::Status::kFailed;
      result.message = LastLine(RunLog(sessions[i]));
    }
    finish(i);
  }
  for (const BatchSessionResult& r : summary.sessions) {
    summary.done += r.status == BatchSessionResult::Status::kDone;
    summary.up_to_date += r.status == BatchSessionResult::Status::kUpToDate;
    summary.failed += r.status == BatchSessionResult::Status::kFailed;
  }
  summary.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return summary;
}

}  // namespace hamilton::app
