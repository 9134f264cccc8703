# One Google Benchmark executable per *_bench.cpp.
file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(bench_source ${benches})
  get_filename_component(name ${bench_source} NAME_WE)
  add_executable(${name} ${bench_source})
  target_link_libraries(${name} PRIVATE hamilton_core hamilton_synthetic hamilton_calib
                                        hamilton_reconstruct hamilton_solve hamilton_report
                                        benchmark::benchmark
                                        CLI11::CLI11)
  hamilton_set_warnings(${name})
endforeach()
# report_bench writes a page with the bundle next to the hamilton binary and times it in Chromium.
target_compile_definitions(report_bench PRIVATE
  HAMILTON_REPORT_WEB_DIR="${HAMILTON_REPORT_WEB_DIR}"
  HAMILTON_REPORT_NODE_MODULES="${HAMILTON_REPORT_NODE_MODULES}"
  HAMILTON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(report_bench hamilton_report_web)
# decode_bench compares libspng too when Debian's libspng-dev is installed.
if(SPNG_FOUND)
  target_link_libraries(decode_bench PRIVATE PkgConfig::SPNG)
  target_compile_definitions(decode_bench PRIVATE HAMILTON_HAVE_SPNG)
endif()
