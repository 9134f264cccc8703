include(GoogleTest)
find_package(nlohmann_json 3 REQUIRED)  # test vectors (JSON) in tests/core

# Shared test helpers: temporary folders, the shared data path, Eigen matchers.
add_library(hamilton_testing STATIC testing.cpp)
target_include_directories(hamilton_testing PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hamilton_testing PUBLIC hamilton_core GTest::gtest)
get_filename_component(shared_data "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
target_compile_definitions(hamilton_testing PUBLIC
  HAMILTON_SHARED_DATA="${shared_data}"
  HAMILTON_BINARY_DIR="${PROJECT_BINARY_DIR}"
  HAMILTON_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")  # committed test vectors

add_subdirectory(core)
add_subdirectory(synthetic)
add_subdirectory(calib)
add_subdirectory(reconstruct)
add_subdirectory(solve)
add_subdirectory(report)
add_subdirectory(app)
add_subdirectory(e2e)
add_subdirectory(fuzz)
add_subdirectory(batch)
