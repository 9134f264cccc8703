// `hamilton batch` as a user meets it: a study of tiny sessions with one broken among them, run
// twice (the second time nothing is redone), an input touched (that session alone runs again),
// and the Slurm script it writes.
#include "app/batch.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/app/cli_testing.h"
#include "tests/testing.h"

namespace hamilton::app {
namespace {

namespace fs = std::filesystem;

using testing::Hamilton;
using testing::Result;

// A study folder: tiny sessions a and b, and c whose capture file of one camera is broken.
fs::path MakeStudy() {
  const fs::path study = testing::TempDir() / "study";
  for (const char* name : {"a", "b", "c"})
    EXPECT_EQ(Hamilton("synth --preset tiny --seed 4 --out " + (study / name).string()).status, 0);
  std::ofstream(study / "c" / "capture" / "cam_01.csv", std::ios::app) << "3,nan,1,2\n";
  fs::create_directories(study / "notes");  // not a session: ignored inside a study
  return study;
}

TEST(Batch, RunsEverySessionReportsTheBrokenOneAndRedoesNothingUpToDate) {
  const fs::path study = MakeStudy();
  const Result first = Hamilton("batch --jobs 2 " + study.string());
  EXPECT_EQ(first.status, 2) << first.output;  // c failed on bad input
  EXPECT_NE(first.output.find("3 sessions: 2 done, 0 up to date, 1 failed"), std::string::npos)
      << first.output;
  EXPECT_NE(first.output.find("cam_01.csv"), std::string::npos) << first.output;  // c's error
  for (const char* name : {"a", "b"}) {
    EXPECT_TRUE(fs::exists(study / name / "results" / "markers.c3d")) << name;
    EXPECT_TRUE(fs::exists(study / name / "results" / "joints.csv")) << name;
  }
  const Result second = Hamilton("batch " + study.string());
  EXPECT_NE(second.output.find("3 sessions: 0 done, 2 up to date, 1 failed"), std::string::npos)
      << second.output;
  // An input newer than the last run: that session runs again, the other stays.
  const fs::path input = study / "b" / "capture" / "cam_02.csv";
  fs::last_write_time(input, fs::file_time_type::clock::now() + std::chrono::seconds(2));
  const Result third = Hamilton("batch " + (study / "a").string() + " " + (study / "b").string());
  EXPECT_EQ(third.status, 0) << third.output;
  EXPECT_NE(third.output.find("2 sessions: 1 done, 1 up to date, 0 failed"), std::string::npos)
      << third.output;
}

TEST(Batch, NotASessionIsBadInputNamingIt) {
  const fs::path empty = testing::TempDir() / "empty";
  fs::create_directories(empty);
  const Result r = Hamilton("batch " + empty.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(empty.string()), std::string::npos) << r.output;
  EXPECT_EQ(Hamilton("batch --jobs -1 " + empty.string()).status, 2);
}

TEST(Batch, SlurmScriptHasOneArrayTaskPerSessionAndQuotesPaths) {
  SlurmOptions options;
  options.cpus_per_task = 3;
  options.mem_mb = 2048;
  options.partition = "short";
  const std::string script = SlurmArrayScript({"/data/it's/s1", "/data/s2"}, "/opt/hamilton",
                                              {"--keep-rig"}, options, "/logs");
  for (const char* expected :
       {"#SBATCH --array=0-1\n", "#SBATCH --cpus-per-task=3\n", "#SBATCH --mem=2048M\n",
        "#SBATCH --partition=short\n", "#SBATCH --output=/logs/hamilton-%A_%a.out\n",
        "  '/data/it'\\''s/s1'\n", "'/opt/hamilton' run \"$SESSION\" '--keep-rig'\n",
        "HAMILTON_THREADS=\"${SLURM_CPUS_PER_TASK:-3}\""})
    EXPECT_NE(script.find(expected), std::string::npos) << expected << "\n" << script;
  SlurmOptions no_cpu;
  no_cpu.cpus_per_task = 0;
  EXPECT_FALSE(no_cpu.Check().empty());
}

}  // namespace
}  // namespace hamilton::app
