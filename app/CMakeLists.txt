# The `hamilton` program: main.cpp dispatches to one thin file per subcommand.
include(GNUInstallDirs)
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hamilton ${app_sources})
target_link_libraries(hamilton PRIVATE hamilton_core hamilton_synthetic hamilton_calib
                                       hamilton_reconstruct hamilton_solve CLI11::CLI11 Threads::Threads)
hamilton_set_warnings(hamilton)
install(TARGETS hamilton RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
