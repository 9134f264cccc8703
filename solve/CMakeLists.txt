hamilton_add_library(solve DEPS hamilton_core Ceres::ceres)

# Shipped models (solve/models/*.toml) are found by name: in the installed data folder, then in
# this source folder (so that a build tree finds them without installing).
include(GNUInstallDirs)
target_compile_definitions(
  hamilton_solve
  PRIVATE HAMILTON_MODELS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models"
          HAMILTON_MODELS_INSTALL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/hamilton/models")
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/hamilton/models
        FILES_MATCHING PATTERN "*.toml")
