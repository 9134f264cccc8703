hamilton_add_library(reconstruct DEPS hamilton_core Ceres::ceres flann::flann_cpp opencv_core
                         opencv_imgproc opencv_imgcodecs opencv_videoio)
