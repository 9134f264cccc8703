#include "tests/testing.h"

#include <unistd.h>

namespace hamilton::testing {

namespace fs = std::filesystem;

fs::path TempDir() {
  const ::testing::UnitTest* unit = ::testing::UnitTest::GetInstance();
  const ::testing::TestInfo* info = unit->current_test_info();
  const ::testing::TestSuite* suite = unit->current_test_suite();
  // Outside a test (a suite's SetUpTestSuite), the suite's folder is this process's: ctest runs
  // every test of a suite in its own process, at once with -j, and each sets the suite up.
  std::string name = info    ? std::string(info->test_suite_name()) + "." + info->name()
                     : suite ? std::string(suite->name()) + ".suite-" + std::to_string(getpid())
                             : "unknown-" + std::to_string(getpid());
  for (char& c : name)
    if (c == '/') c = '_';
  const fs::path dir = fs::path(HAMILTON_BINARY_DIR) / "test_tmp" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path SharedData(const std::string& relative) {
  const fs::path root(HAMILTON_SHARED_DATA);
  if (!fs::exists(root)) return {};
  return root / relative;
}

}  // namespace hamilton::testing
