#include "calib/detect/apriltag_detector.h"

#include <array>
#include <map>
#include <utility>

#include <apriltag.h>
#include <tag16h5.h>
#include <tag25h9.h>
#include <tag36h10.h>
#include <tag36h11.h>
#include <tagCircle21h7.h>
#include <tagCircle49h12.h>
#include <tagCustom48h12.h>
#include <tagStandard41h12.h>
#include <tagStandard52h13.h>

#include "core/error.h"

namespace hamilton {

namespace {

struct Family {
  const char* name;
  apriltag_family_t* (*create)();
  void (*destroy)(apriltag_family_t*);
};

constexpr Family kFamilies[] = {
    {"tag36h11", tag36h11_create, tag36h11_destroy},
    {"tag36h10", tag36h10_create, tag36h10_destroy},
    {"tag25h9", tag25h9_create, tag25h9_destroy},
    {"tag16h5", tag16h5_create, tag16h5_destroy},
    {"tagStandard41h12", tagStandard41h12_create, tagStandard41h12_destroy},
    {"tagStandard52h13", tagStandard52h13_create, tagStandard52h13_destroy},
    {"tagCircle21h7", tagCircle21h7_create, tagCircle21h7_destroy},
    {"tagCircle49h12", tagCircle49h12_create, tagCircle49h12_destroy},
    {"tagCustom48h12", tagCustom48h12_create, tagCustom48h12_destroy},
};

const Family* FindFamily(const std::string& name) {
  for (const Family& family : kFamilies)
    if (name == family.name) return &family;
  return nullptr;
}

struct DetectorDeleter {
  void operator()(apriltag_detector_t* detector) const { apriltag_detector_destroy(detector); }
};
struct DetectionsDeleter {
  void operator()(zarray_t* detections) const { apriltag_detections_destroy(detections); }
};

}  // namespace

std::string AprilTagDetectorOptions::Check() const {
  if (!(quad_decimate >= 1.0)) return "AprilTagDetectorOptions: quad_decimate must be at least 1";
  if (!(quad_sigma >= 0.0)) return "AprilTagDetectorOptions: quad_sigma must not be negative";
  if (!(decode_sharpening >= 0.0))
    return "AprilTagDetectorOptions: decode_sharpening must not be negative";
  if (num_threads < 1) return "AprilTagDetectorOptions: num_threads must be positive";
  if (max_hamming < 0 || max_hamming > 3)
    return "AprilTagDetectorOptions: max_hamming must be in [0, 3]";
  if (!(min_decision_margin >= 0.0))
    return "AprilTagDetectorOptions: min_decision_margin must not be negative";
  return "";
}

bool IsAprilTagFamily(const std::string& family) { return FindFamily(family) != nullptr; }

struct AprilTagDetector::Impl {
  AprilTagDetectorOptions options;
  int num_board_tags = 0;  // 0 for loose tags
  // The family outlives the detector, which points to it: members are destroyed in reverse order.
  std::unique_ptr<apriltag_family_t, void (*)(apriltag_family_t*)> family{nullptr, nullptr};
  std::unique_ptr<apriltag_detector_t, DetectorDeleter> detector;

  Impl(const std::string& family_name, const AprilTagDetectorOptions& detector_options)
      : options(detector_options) {
    const std::string problem = options.Check();
    CheckArgument(problem.empty(), problem);
    const Family* found = FindFamily(family_name);
    CheckArgument(found != nullptr, "AprilTagDetector: unknown family \"" + family_name +
                                        "\" (expected tag36h11, tag25h9, tag16h5, "
                                        "tagStandard41h12, tagCircle21h7, ...)");
    family = {found->create(), found->destroy};
    CheckArgument(family != nullptr, "AprilTagDetector: cannot create family " + family_name);
    detector.reset(apriltag_detector_create());
    CheckArgument(detector != nullptr, "AprilTagDetector: cannot create the detector");
    apriltag_detector_add_family_bits(detector.get(), family.get(), options.max_hamming);
    detector->quad_decimate = static_cast<float>(options.quad_decimate);
    detector->quad_sigma = static_cast<float>(options.quad_sigma);
    detector->refine_edges = options.refine_edges;
    detector->decode_sharpening = options.decode_sharpening;
    detector->nthreads = options.num_threads;
    detector->debug = false;
  }
};

AprilTagDetector::AprilTagDetector(const std::string& family,
                                   const AprilTagDetectorOptions& options)
    : impl_(std::make_unique<Impl>(family, options)) {}

AprilTagDetector::AprilTagDetector(const BoardConfig& board,
                                   const AprilTagDetectorOptions& options) {
  CheckArgument(board.type == BoardType::kAprilTagGrid,
                "AprilTagDetector: the board is not an apriltag_grid board");
  const std::string problem = board.Check();
  CheckArgument(problem.empty(), "AprilTagDetector: " + problem);
  impl_ = std::make_unique<Impl>(board.family, options);
  impl_->num_board_tags = board.cols * board.rows;
  CheckArgument(impl_->family->ncodes >= static_cast<uint32_t>(impl_->num_board_tags),
                "AprilTagDetector: family " + board.family + " has fewer than the " +
                    std::to_string(impl_->num_board_tags) + " tags the board needs");
}

AprilTagDetector::~AprilTagDetector() = default;

BoardDetection AprilTagDetector::Detect(const cv::Mat& grey) const {
  CheckArgument(grey.type() == CV_8UC1, "AprilTagDetector::Detect: needs an 8-bit grey image");
  // The library reads the image through a stride; a non-continuous ROI is fine.
  image_u8_t image{grey.cols, grey.rows, static_cast<int32_t>(grey.step[0]),
                   const_cast<uint8_t*>(grey.ptr<uint8_t>(0))};
  const std::unique_ptr<zarray_t, DetectionsDeleter> detections(
      apriltag_detector_detect(impl_->detector.get(), &image));
  CheckArgument(detections != nullptr, "AprilTagDetector::Detect: the library failed");
  BoardDetection result;
  std::map<int, int> count;  // a board tag seen twice (a reflection, a second board) is ambiguous
  for (int i = 0; i < zarray_size(detections.get()); ++i) {
    apriltag_detection_t* detection = nullptr;
    zarray_get(detections.get(), i, &detection);
    if (detection->decision_margin < impl_->options.min_decision_margin) continue;
    std::array<Eigen::Vector2d, 4> corners;
    for (int k = 0; k < 4; ++k)
      corners[k] = Eigen::Vector2d(detection->p[k][0] - kAprilTagPixelOffset,
                                   detection->p[k][1] - kAprilTagPixelOffset);
    result.tag_ids.push_back(detection->id);
    result.tag_corners.push_back(corners);
    ++count[detection->id];
  }
  for (size_t i = 0; i < result.tag_ids.size(); ++i) {
    const int id = result.tag_ids[i];
    if (id >= impl_->num_board_tags || count[id] > 1) continue;
    for (int k = 0; k < 4; ++k) {
      result.corner_ids.push_back(4 * id + k);
      result.pixels.push_back(result.tag_corners[i][k]);
    }
  }
  SortCornersById(&result);
  return result;
}

}  // namespace hamilton
