// AprilTag detection: the library's expected corners on real photos
// (../shared/data/images/apriltag), and rendered AprilTag grids with exact truth (corner order as
// core/board.h numbers grid corners, pixel-centre convention, every standard family).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>

#include <apriltag.h>
#include <gtest/gtest.h>
#include <tag36h11.h>
#include <opencv2/imgcodecs.hpp>

#include "calib/camera_calibration.h"
#include "calib/detect/apriltag_detector.h"
#include "calib/detect/board_detector.h"
#include "tests/calib/detect_testing.h"
#include "tests/testing.h"

#include <tag16h5.h>
#include <tag25h9.h>
#include <tagCircle21h7.h>
#include <tagStandard41h12.h>

namespace hamilton {
namespace {

struct ExpectedTag {
  int id = 0;
  std::array<Eigen::Vector2d, 4> corners;
};

// Lines `id, (x y), (x y), (x y), (x y)`.
std::vector<ExpectedTag> ReadExpected(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<ExpectedTag> tags;
  std::string line;
  const std::regex number(R"([-+]?[0-9]*\.?[0-9]+)");
  while (std::getline(in, line)) {
    std::vector<double> values;
    for (auto it = std::sregex_iterator(line.begin(), line.end(), number);
         it != std::sregex_iterator(); ++it)
      values.push_back(std::stod(it->str()));
    if (values.size() != 9) continue;
    ExpectedTag tag;
    tag.id = static_cast<int>(values[0]);
    for (int k = 0; k < 4; ++k)
      tag.corners[k] = Eigen::Vector2d(values[1 + 2 * k], values[2 + 2 * k]);
    tags.push_back(tag);
  }
  return tags;
}

TEST(AprilTagDetector, MatchesTheLibrarysExpectedCornersOnRealPhotos) {
  HAMILTON_REQUIRE_SHARED(dir, "images/apriltag");
  AprilTagDetectorOptions
      options;  // as the library's own test: quad_decimate 1, no edge refinement
  options.quad_decimate = 1.0;
  options.refine_edges = false;
  options.max_hamming = 2;
  const AprilTagDetector detector("tag36h11", options);
  int photos = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".jpg") continue;
    std::filesystem::path expected_path = entry.path();
    expected_path.replace_extension(".txt");
    const std::vector<ExpectedTag> expected = ReadExpected(expected_path);
    ASSERT_FALSE(expected.empty()) << expected_path;
    const cv::Mat image = cv::imread(entry.path().string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(image.empty()) << entry.path();
    const BoardDetection detection = detector.Detect(image);
    EXPECT_EQ(detection.tag_ids.size(), expected.size()) << entry.path().filename();
    std::vector<bool> used(detection.tag_ids.size(), false);
    double worst = 0.0;
    for (const ExpectedTag& tag : expected) {
      int match = -1;
      double match_error = 1e9;
      for (size_t i = 0; i < detection.tag_ids.size(); ++i) {
        if (used[i] || detection.tag_ids[i] != tag.id) continue;
        double error = 0.0;
        // The expected corners are the library's, in its convention (see apriltag_detector.h).
        for (int k = 0; k < 4; ++k)
          error = std::max(error, (detection.tag_corners[i][k] +
                                   Eigen::Vector2d::Constant(kAprilTagPixelOffset) - tag.corners[k])
                                      .norm());
        if (error < match_error) {
          match_error = error;
          match = static_cast<int>(i);
        }
      }
      ASSERT_GE(match, 0) << entry.path().filename() << ": tag " << tag.id << " not found";
      used[match] = true;
      EXPECT_LT(match_error, 0.5) << entry.path().filename() << " at "
                                  << tag.corners[0].transpose();
      worst = std::max(worst, match_error);
    }
    std::printf("%s: %zu tags, worst corner %.4f px\n", entry.path().filename().c_str(),
                expected.size(), worst);
    ++photos;
  }
  EXPECT_EQ(photos, 3);
}

struct FamilyDeleter {
  void (*destroy)(apriltag_family_t*);
  void operator()(apriltag_family_t* family) const { destroy(family); }
};

// libapriltag 3.3 does not export image_u8_destroy; its images are two calloc'd blocks.
struct TagImageDeleter {
  void operator()(image_u8_t* image) const {
    std::free(image->buf);
    std::free(image);
  }
};

struct RenderedGrid {
  cv::Mat flat;
  std::vector<Eigen::Vector2d> truth_in_flat;  // per board corner id
  cv::Matx33d flat_to_board;                   // flat pixel -> board metres
};

// A grid of `board.cols` x `board.rows` tags, each quad (width_at_border modules) `module_px`
// pixels a module, on white with a margin.
RenderedGrid RenderGrid(const BoardConfig& board, apriltag_family_t* family, int module_px) {
  const int border = (family->total_width - family->width_at_border) / 2;  // modules
  const double px_per_m = family->width_at_border * module_px / board.square_m;
  const int margin = 2 * family->total_width * module_px;
  const double pitch_m = board.square_m + board.marker_m;
  const int width = static_cast<int>(std::ceil(board.cols * pitch_m * px_per_m)) + 2 * margin;
  const int height = static_cast<int>(std::ceil(board.rows * pitch_m * px_per_m)) + 2 * margin;
  RenderedGrid grid;
  grid.flat = cv::Mat(height, width, CV_8UC1, cv::Scalar(255));
  const std::vector<Eigen::Vector3d> corners = board.CornersInBoard();
  for (int r = 0; r < board.rows; ++r)
    for (int c = 0; c < board.cols; ++c) {
      const int t = r * board.cols + c;
      const std::unique_ptr<image_u8_t, TagImageDeleter> tag(apriltag_to_image(family, t));
      const cv::Mat small(tag->height, tag->width, CV_8UC1, tag->buf, tag->stride);
      cv::Mat big;
      cv::resize(small, big, cv::Size(), module_px, module_px, cv::INTER_NEAREST);
      // The quad's top-left pixel edge must sit at an integer pixel edge for exact truth. Where
      // tag t goes is the board's tag order (its corner k = 3 is the top-left one).
      const Eigen::Vector3d& top_left = corners[4 * t + 3];
      const int x0 = margin + static_cast<int>(std::lround(top_left.x() * px_per_m));
      const int y0 = margin + static_cast<int>(std::lround(top_left.y() * px_per_m));
      big.copyTo(grid.flat(
          cv::Rect(x0 - border * module_px, y0 - border * module_px, big.cols, big.rows)));
    }
  // Truth: board corner positions through the same placement (lround above is exact when
  // pitch_m * px_per_m is an integer, which the tests choose).
  const double s = 1.0 / px_per_m;
  grid.flat_to_board = cv::Matx33d(s, 0, (0.5 - margin) * s, 0, s, (0.5 - margin) * s, 0, 0, 1);
  for (const Eigen::Vector3d& p : board.CornersInBoard())
    grid.truth_in_flat.emplace_back(margin + p.x() * px_per_m - 0.5,
                                    margin + p.y() * px_per_m - 0.5);
  return grid;
}

struct FamilyCase {
  const char* name;
  apriltag_family_t* (*create)();
  void (*destroy)(apriltag_family_t*);
};

struct GridErrors {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  double rms = 0.0, worst = 0.0;
  int n = 0;
};

// A grid of `cols` x `rows` tags of `family`, tag side `square_m`, gaps `gap_m`, tag 0 at the
// top-left.
BoardConfig AprilGrid(const char* family, int cols, int rows, double square_m, double gap_m) {
  BoardConfig board;
  board.type = BoardType::kAprilTagGrid;
  board.family = family;
  board.cols = cols;
  board.rows = rows;
  board.square_m = square_m;
  board.marker_m = gap_m;
  return board;
}

// Detects a rendered 4 x 3 grid of `family_case` in the six test views; expects
// `expected_per_view` corners a view (-1: all; 0: any number).
GridErrors MeasureGrid(const FamilyCase& family_case, const AprilTagDetectorOptions& options,
                       int expected_per_view) {
  const std::unique_ptr<apriltag_family_t, FamilyDeleter> family(family_case.create(),
                                                                 {family_case.destroy});
  // Tag side = width_at_border modules; gap = 2 * total_width / width_at_border... chosen as an
  // integer number of modules so that the layout is pixel exact.
  const int gap_modules = family->total_width - family->width_at_border + 2;
  const double square_m = 0.04;
  const BoardConfig board =
      AprilGrid(family_case.name, 4, 3, square_m, square_m * gap_modules / family->width_at_border);
  const int module_px = 12;
  const RenderedGrid grid = RenderGrid(board, family.get(), module_px);
  BoardDetectorOptions detector_options;
  detector_options.apriltag = options;
  const BoardDetector detector(board, detector_options);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double sum_sq = 0.0, worst = 0.0;
  int n = 0;
  int view = 0;
  for (const auto& quad : testing::TestQuads()) {
    const cv::Matx33d h = testing::HomographyTo(grid.flat.size(), quad);
    const cv::Mat image =
        testing::RenderWarped(grid.flat, h, cv::Size(800, 600), 4, 0.7, 2.0, view);
    const BoardDetection detection = detector.Detect(image);
    if (expected_per_view != 0) {
      EXPECT_EQ(detection.size(), expected_per_view < 0 ? board.NumCorners() : expected_per_view)
          << family_case.name << " view " << view;
    }
    for (int i = 0; i < detection.size(); ++i) {
      const Eigen::Vector2d e =
          detection.pixels[i] -
          testing::ApplyHomography(h, grid.truth_in_flat[detection.corner_ids[i]]);
      sum += e;
      sum_sq += e.squaredNorm();
      worst = std::max(worst, e.norm());
      ++n;
    }
    ++view;
  }
  GridErrors errors;
  errors.n = n;
  if (n == 0) return errors;
  errors.mean = sum / n;
  errors.rms = std::sqrt(sum_sq / n);
  errors.worst = worst;
  std::printf(
      "%s (decimate %.0f, refine_edges %d): n=%d mean (%+.4f, %+.4f) px, rms %.4f px, "
      "max %.4f px\n",
      family_case.name, options.quad_decimate, options.refine_edges, n, errors.mean.x(),
      errors.mean.y(), errors.rms, errors.worst);
  return errors;
}

class RenderedAprilGrid : public ::testing::TestWithParam<FamilyCase> {};

TEST_P(RenderedAprilGrid, CornersInBoardOrderWithoutBias) {
  const GridErrors errors = MeasureGrid(GetParam(), AprilTagDetectorOptions{}, -1);
  ASSERT_GT(errors.n, 0);
  // A wrong corner order would put corners a whole tag side away.
  EXPECT_LT(errors.worst, 0.5);
  EXPECT_LT(errors.mean.norm(), 0.05);
  EXPECT_LT(errors.rms, 0.15);
}

TEST(AprilTagDetector, PixelConventionHoldsWithEveryQuadOption) {
  const FamilyCase family{"tag36h11", tag36h11_create, tag36h11_destroy};
  for (const double decimate : {1.0, 2.0})
    for (const bool refine_edges : {false, true}) {
      AprilTagDetectorOptions options;
      options.quad_decimate = decimate;
      options.refine_edges = refine_edges;
      // Decimated quads may miss the smallest tags.
      const GridErrors errors = MeasureGrid(family, options, decimate > 1 ? 0 : -1);
      ASSERT_GT(errors.n, 0);
      EXPECT_LT(errors.mean.norm(), decimate > 1 && !refine_edges ? 0.3 : 0.05)
          << "decimate " << decimate << " refine_edges " << refine_edges;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Families, RenderedAprilGrid,
    ::testing::Values(FamilyCase{"tag36h11", tag36h11_create, tag36h11_destroy},
                      FamilyCase{"tag25h9", tag25h9_create, tag25h9_destroy},
                      FamilyCase{"tag16h5", tag16h5_create, tag16h5_destroy},
                      FamilyCase{"tagStandard41h12", tagStandard41h12_create,
                                 tagStandard41h12_destroy},
                      FamilyCase{"tagCircle21h7", tagCircle21h7_create, tagCircle21h7_destroy}),
    [](const ::testing::TestParamInfo<FamilyCase>& param) {
      return std::string(param.param.name);
    });

TEST(AprilTagDetector, FindsInvertedGrids) {
  const std::unique_ptr<apriltag_family_t, FamilyDeleter> family(tag36h11_create(),
                                                                 {tag36h11_destroy});
  const BoardConfig board = AprilGrid("tag36h11", 4, 3, 0.04, 0.02);  // gap: 4 of 8 modules
  const RenderedGrid grid = RenderGrid(board, family.get(), 12);
  const cv::Matx33d h = testing::HomographyTo(grid.flat.size(), testing::TestQuads()[0]);
  cv::Mat image = testing::RenderWarped(grid.flat, h, cv::Size(800, 600));
  cv::bitwise_not(image, image);
  const BoardDetection detection = BoardDetector(board).Detect(image);
  EXPECT_TRUE(detection.inverted);
  ASSERT_EQ(detection.size(), board.NumCorners());
  for (int i = 0; i < detection.size(); ++i)
    EXPECT_LT((detection.pixels[i] -
               testing::ApplyHomography(h, grid.truth_in_flat[detection.corner_ids[i]]))
                  .norm(),
              0.5);
}

// Detection through calibration: a pinhole camera seen through eight rendered grid poses (a wrong
// corner order would not fit).
// Eight views of a rendered 6 x 4 tag36h11 grid printed in `printed` order, detected and
// calibrated as a board of `assumed` order.
CameraIntrinsicsSummary CalibrateRenderedGrid(TagOrder printed, TagOrder assumed, Camera* camera) {
  const std::unique_ptr<apriltag_family_t, FamilyDeleter> family(tag36h11_create(),
                                                                 {tag36h11_destroy});
  BoardConfig board = AprilGrid("tag36h11", 6, 4, 0.032, 0.012);  // gap: 3 of 8 modules
  board.tag_order = printed;
  const RenderedGrid grid = RenderGrid(board, family.get(), 10);
  board.tag_order = assumed;
  const double pitch = board.square_m + board.marker_m;
  const cv::Point2d centre(0.5 * (board.cols * pitch - board.marker_m),
                           0.5 * (board.rows * pitch - board.marker_m));
  const testing::RenderedCalibration rendered = testing::CalibrateRenderedCamera(
      board, grid.flat, grid.flat_to_board, centre, "AprilTag grid");
  for (size_t frame = 0; frame < rendered.corners_per_view.size(); ++frame)
    EXPECT_EQ(rendered.corners_per_view[frame], board.NumCorners()) << "pose " << frame;
  *camera = rendered.camera;
  return rendered.summary;
}

TEST(AprilTagDetector, GridCalibratesARenderedCameraInEitherTagOrder) {
  // Top-left (OpenCV's GridBoard) and bottom-left (Kalibr's aprilgrid) prints, each read with its
  // own order: the camera within 0.2 % and 1 px (8 views, 96 corners each, 2 grey levels of noise).
  for (const TagOrder order : {TagOrder::kTopLeft, TagOrder::kBottomLeft}) {
    Camera camera;
    const CameraIntrinsicsSummary summary = CalibrateRenderedGrid(order, order, &camera);
    EXPECT_EQ(summary.num_used, 8);
    EXPECT_NEAR(camera.fx(), 700.0, 1.4);
    EXPECT_NEAR(camera.fy(), 705.0, 1.4);
    EXPECT_NEAR(camera.cx(), 402.3, 1.0);
    EXPECT_NEAR(camera.cy(), 297.8, 1.0);
    EXPECT_LT(summary.rms_px, 0.15);
  }
}

TEST(AprilTagDetector, AKalibrGridReadInTheWrongOrderDoesNotFit) {
  // The rows of tags flipped but not the tags themselves: no plane fits, the error is pixels.
  Camera camera;
  const CameraIntrinsicsSummary summary =
      CalibrateRenderedGrid(TagOrder::kBottomLeft, TagOrder::kTopLeft, &camera);
  EXPECT_GT(summary.rms_px, 1.0);
}

TEST(AprilTagDetector, RejectsUnknownFamiliesAndBadOptions) {
  EXPECT_THROW(AprilTagDetector("tag99h1"), std::invalid_argument);
  AprilTagDetectorOptions options;
  options.quad_decimate = 0.5;
  EXPECT_THROW(AprilTagDetector("tag36h11", options), std::invalid_argument);
  EXPECT_TRUE(IsAprilTagFamily("tagStandard41h12"));
  EXPECT_TRUE(IsAprilTagFamily("tagCircle21h7"));
}

TEST(AprilTagDetector, EmptyOnABlankImage) {
  const AprilTagDetector detector("tag36h11");
  EXPECT_TRUE(detector.Detect(cv::Mat(480, 640, CV_8UC1, cv::Scalar(200))).tag_ids.empty());
}

}  // namespace
}  // namespace hamilton
