# libFuzzer targets: one executable per *_fuzz.cpp, linking hamilton_core. Needs clang:
#   sh scripts/fuzz.sh [SECONDS]   (the recipe: configure, build, run each target on real seeds), or
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang -DHAMILTON_BUILD_FUZZ=ON
#   cmake --build build-fuzz && build-fuzz/fuzz/c3d_fuzz -max_total_time=300 CORPUS_DIR
# The library itself is instrumented too (coverage, ASan, UBSan), or the fuzzer would be blind.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HAMILTON_BUILD_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()

set(HAMILTON_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                        -fno-omit-frame-pointer)
target_compile_options(hamilton_core PRIVATE -fsanitize=fuzzer-no-link ${HAMILTON_SANITIZERS})

file(GLOB fuzzers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(fuzz_source ${fuzzers})
  get_filename_component(name ${fuzz_source} NAME_WE)
  add_executable(${name} ${fuzz_source})
  target_link_libraries(${name} PRIVATE hamilton_core PkgConfig::LIBDEFLATE)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${HAMILTON_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${HAMILTON_SANITIZERS})
  hamilton_set_warnings(${name})
endforeach()
