hamilton_add_library(calib DEPS hamilton_core Ceres::ceres opencv_core opencv_calib3d opencv_imgproc
                         opencv_imgcodecs opencv_aruco opencv_videoio apriltag::apriltag)
