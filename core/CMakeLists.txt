hamilton_add_library(core DEPS Eigen3::Eigen opencv_core opencv_calib3d opencv_imgproc opencv_imgcodecs
                        opencv_videoio tomlplusplus::tomlplusplus PkgConfig::LIBDEFLATE
                        PkgConfig::FFMPEG)
