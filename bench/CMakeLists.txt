# One Google Benchmark executable per *_bench.cpp.
file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(bench_source ${benches})
  get_filename_component(name ${bench_source} NAME_WE)
  add_executable(${name} ${bench_source})
  target_link_libraries(${name} PRIVATE hamilton_core hamilton_synthetic hamilton_calib
                                        hamilton_reconstruct hamilton_solve benchmark::benchmark
                                        CLI11::CLI11)
  hamilton_set_warnings(${name})
endforeach()
