hamilton_add_library(solve DEPS hamilton_core Ceres::ceres)
