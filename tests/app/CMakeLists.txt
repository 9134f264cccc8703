hamilton_add_tests(app LIBS hamilton_core hamilton_batch)
# The command-line tests run the real program.
file(GLOB app_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(test_source ${app_tests})
  get_filename_component(name ${test_source} NAME_WE)
  add_dependencies(app_${name} hamilton)
  target_compile_definitions(app_${name} PRIVATE HAMILTON_PROGRAM="$<TARGET_FILE:hamilton>")
endforeach()
# The two-subject run is scored through the evaluation library, as `hamilton evaluate` does.
target_link_libraries(app_cli_two_subjects_test PRIVATE hamilton_synthetic)
# The session's gap filling is a library of the program (app/session_fill.h).
target_link_libraries(app_session_fill_test PRIVATE hamilton_session_fill hamilton_synthetic)
# The labelling from the solved pose likewise (app/session_relabel.h).
target_link_libraries(app_session_relabel_test PRIVATE hamilton_session_relabel hamilton_synthetic)
