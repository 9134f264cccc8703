# The HTML report and 3D viewer (see docs/report.md). The C++ library collects the data and writes
# the page; report/web holds its JavaScript (three.js, uPlot, from npm, pinned by
# package-lock.json), bundled by esbuild into one report.js + report.css that every page inlines.
hamilton_add_library(report DEPS hamilton_core ZLIB::ZLIB)

# npm ci into the build tree (the source tree stays clean), then the bundle into
# <build>/app/report_web/, next to the hamilton binary, where it finds them at run time.
find_program(HAMILTON_NODE node)
find_program(HAMILTON_NPM npm)
set(web_source ${CMAKE_CURRENT_SOURCE_DIR}/web)
set(web_build ${CMAKE_CURRENT_BINARY_DIR}/web)
set(HAMILTON_REPORT_WEB_DIR ${PROJECT_BINARY_DIR}/app/report_web CACHE INTERNAL "")
set(HAMILTON_REPORT_NODE_MODULES ${web_build}/node_modules CACHE INTERNAL "")
if(HAMILTON_NODE AND HAMILTON_NPM)
  add_custom_command(
    OUTPUT ${web_build}/node_modules/.hamilton-stamp
    COMMAND ${CMAKE_COMMAND} -E make_directory ${web_build}
    COMMAND ${CMAKE_COMMAND} -E copy ${web_source}/package.json ${web_source}/package-lock.json
            ${web_build}/
    COMMAND ${CMAKE_COMMAND} -E env PUPPETEER_SKIP_DOWNLOAD=1 ${HAMILTON_NPM} ci --no-audit
            --no-fund --loglevel=error
    COMMAND ${CMAKE_COMMAND} -E touch ${web_build}/node_modules/.hamilton-stamp
    WORKING_DIRECTORY ${web_build}
    DEPENDS ${web_source}/package.json ${web_source}/package-lock.json
    COMMENT "npm ci (report/web: three.js, uPlot, esbuild, puppeteer-core)")
  file(GLOB web_sources CONFIGURE_DEPENDS ${web_source}/src/*.js ${web_source}/src/*.css)
  add_custom_command(
    OUTPUT ${HAMILTON_REPORT_WEB_DIR}/report.js ${HAMILTON_REPORT_WEB_DIR}/report.css
    COMMAND ${HAMILTON_NODE} ${web_source}/build.mjs ${web_build}/node_modules
            ${HAMILTON_REPORT_WEB_DIR}
    DEPENDS ${web_build}/node_modules/.hamilton-stamp ${web_source}/build.mjs ${web_sources}
    COMMENT "esbuild: report/web -> app/report_web/report.{js,css}")
  add_custom_target(hamilton_report_web ALL DEPENDS ${HAMILTON_REPORT_WEB_DIR}/report.js)
else()
  message(WARNING "node or npm not found: the HTML report's JavaScript is not built "
                  "(scripts/install-deps.sh installs them); hamilton report and view will fail")
  add_custom_target(hamilton_report_web)
endif()
