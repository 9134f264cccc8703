# The `hamilton` program: main.cpp dispatches to one thin file per subcommand.
# `hamilton batch`'s runner and Slurm script writer are a library of their own, which the tests
# call directly.
add_library(hamilton_batch STATIC batch.cpp slurm_script.cpp)
target_include_directories(hamilton_batch PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hamilton_batch PUBLIC hamilton_core)
hamilton_set_warnings(hamilton_batch)

# The subject step of `hamilton run`, which spans reconstruct and solve, likewise.
add_library(hamilton_session_subject STATIC session_subject.cpp)
target_include_directories(hamilton_session_subject PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hamilton_session_subject PUBLIC hamilton_reconstruct hamilton_solve)
hamilton_set_warnings(hamilton_session_subject)

# The gap filling of a session, whose model pass spans reconstruct and solve, likewise.
add_library(hamilton_session_fill STATIC session_fill.cpp)
target_include_directories(hamilton_session_fill PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hamilton_session_fill PUBLIC hamilton_reconstruct hamilton_solve)
hamilton_set_warnings(hamilton_session_fill)

# The labelling from the solved pose after solve (app/session_relabel.h), likewise.
add_library(hamilton_session_relabel STATIC session_relabel.cpp)
target_include_directories(hamilton_session_relabel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hamilton_session_relabel PUBLIC hamilton_session_fill)
hamilton_set_warnings(hamilton_session_relabel)

include(GNUInstallDirs)
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM app_sources ${CMAKE_CURRENT_SOURCE_DIR}/batch.cpp
                             ${CMAKE_CURRENT_SOURCE_DIR}/slurm_script.cpp
                             ${CMAKE_CURRENT_SOURCE_DIR}/session_subject.cpp
                             ${CMAKE_CURRENT_SOURCE_DIR}/session_fill.cpp
                             ${CMAKE_CURRENT_SOURCE_DIR}/session_relabel.cpp)
add_executable(hamilton ${app_sources})
target_link_libraries(hamilton PRIVATE hamilton_core hamilton_synthetic hamilton_calib
                                       hamilton_reconstruct hamilton_solve hamilton_batch
                                       hamilton_session_subject hamilton_session_fill
                                       hamilton_session_relabel
                                       hamilton_report
                                       CLI11::CLI11 Threads::Threads)
hamilton_set_warnings(hamilton)
# The report's JavaScript bundle goes to report_web/ beside the binary (report/CMakeLists.txt).
add_dependencies(hamilton hamilton_report_web)
install(TARGETS hamilton RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
