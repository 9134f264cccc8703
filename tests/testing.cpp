#include "tests/testing.h"

namespace hamilton::testing {

namespace fs = std::filesystem;

fs::path TempDir() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "unknown";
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
