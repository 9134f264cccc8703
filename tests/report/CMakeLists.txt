# The report's unit tests, and the browser test: node drives headless Chromium (puppeteer-core
# from report/web's node_modules) over the report of a `tiny` session and `hamilton view` of a
# real C3D; it skips (exit 77) where /usr/bin/chromium is absent. Screenshots go to
# <build>/tests/report/browser/.
add_library(hamilton_report_testing STATIC report_testing.cpp)
target_link_libraries(hamilton_report_testing PUBLIC hamilton_core hamilton_testing)
hamilton_set_warnings(hamilton_report_testing)
hamilton_add_tests(report LIBS hamilton_report hamilton_report_testing)

if(HAMILTON_NODE AND HAMILTON_NPM)
  add_test(NAME report_browser
           COMMAND ${HAMILTON_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.mjs
                   --hamilton $<TARGET_FILE:hamilton>
                   --node-modules ${HAMILTON_REPORT_NODE_MODULES}
                   --out ${CMAKE_CURRENT_BINARY_DIR}/browser
                   --c3d ${shared_data}/c3d/btk-pig/PiG_Motion-FlatFoot-Full.c3d)
  set_tests_properties(report_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
                                                 LABELS report)
endif()
