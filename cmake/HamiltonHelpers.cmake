# Warnings for our own code only; dependencies come in as imported targets, whose include folders
# are system headers (OpenCV 4.6 headers warn under C++20 otherwise).
function(hamilton_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-unused-parameter
                                           $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>
                                           $<$<CXX_COMPILER_ID:Clang>:-Wshadow>)
  # GCC 12 reports a false -Wrestrict inside libstdc++ for "literal" + std::string (GCC bug 105329,
  # fixed in GCC 13): off for GCC 12 only, so that a real warning still stands out.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(HAMILTON_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# hamilton_add_library(<module> DEPS <targets...>): one library per module folder, from every .cpp
# in it and its subfolders.
function(hamilton_add_library module)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(hamilton_${module} STATIC ${sources})
  target_include_directories(hamilton_${module} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(hamilton_${module} PUBLIC ${ARG_DEPS})
  hamilton_set_warnings(hamilton_${module})
endfunction()

# hamilton_add_tests(<module> LIBS <targets...>): one GoogleTest executable per *_test.cpp in the
# current folder, each test case registered with CTest. Tests find ../shared/data through
# HAMILTON_SHARED_DATA and skip with a message when it is absent.
function(hamilton_add_tests module)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  foreach(test_source ${tests})
    get_filename_component(name ${test_source} NAME_WE)
    set(target ${module}_${name})
    add_executable(${target} ${test_source})
    target_link_libraries(${target} PRIVATE ${ARG_LIBS} hamilton_testing GTest::gtest_main)
    hamilton_set_warnings(${target})
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${module})
  endforeach()
endfunction()
