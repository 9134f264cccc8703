# The `hamilton` program: main.cpp dispatches to one thin file per subcommand.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hamilton ${app_sources})
target_link_libraries(hamilton PRIVATE hamilton_core hamilton_synthetic hamilton_calib
                                       hamilton_reconstruct hamilton_solve hamilton_report
                                       CLI11::CLI11 Threads::Threads)
hamilton_set_warnings(hamilton)
# The report's JavaScript bundle goes to report_web/ beside the binary (report/CMakeLists.txt).
add_dependencies(hamilton hamilton_report_web)
