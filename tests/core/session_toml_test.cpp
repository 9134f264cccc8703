#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/text_io.h"
#include "tests/core/text_io_test_util.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;
using testing::ExpectInputError;
using testing::Replace;
using testing::WriteText;

TEST(SessionToml, ReadsTheBalletSession) {
  HAMILTON_REQUIRE_SHARED(path, "sessions/ballet-8cam/session.toml");
  const SessionConfig session = ReadSessionToml(path);
  EXPECT_EQ(session.name, "holdout");
  EXPECT_EQ(session.rate_hz, 120.0);
  EXPECT_EQ(session.frames, 397);
  ASSERT_EQ(session.cameras.size(), 8u);
  EXPECT_EQ(session.cameras[0], "cam_01");
  EXPECT_EQ(session.cameras[7], "cam_08");
  EXPECT_EQ(session.board->type, BoardType::kCharuco);
  EXPECT_EQ(session.board->cols, 7);
  EXPECT_EQ(session.board->rows, 5);
  EXPECT_EQ(session.board->square_m, 0.04);
  EXPECT_EQ(session.board->marker_m, 0.02);
  EXPECT_EQ(session.board->dictionary, "DICT_6X6_250");
  EXPECT_EQ(ReadBoardToml(path).cols, 7);
}

TEST(SessionToml, RoundTrip) {
  const fs::path dir = testing::TempDir();
  SessionConfig session;
  session.name = "walk \"01\"";
  session.rate_hz = 239.97;
  session.frames = 2400;
  session.cameras = {"cam_b", "cam_a", "cam c"};
  session.image_size = {1280, 1024};
  session.board.emplace();
  session.board->type = BoardType::kAprilTagGrid;
  session.board->cols = 6;
  session.board->rows = 4;
  session.board->square_m = 0.0881;
  session.board->marker_m = 0.0264;
  session.board->family = "tag25h9";
  session.board->tag_order = TagOrder::kBottomLeft;
  WriteSessionToml(dir / "session.toml", session);
  const SessionConfig back = ReadSessionToml(dir / "session.toml");
  EXPECT_EQ(back.name, session.name);
  EXPECT_EQ(back.rate_hz, session.rate_hz);
  EXPECT_EQ(back.frames, session.frames);
  EXPECT_EQ(back.cameras, session.cameras);
  EXPECT_EQ(back.image_size, session.image_size);
  EXPECT_EQ(back.board->type, session.board->type);
  EXPECT_EQ(back.board->cols, session.board->cols);
  EXPECT_EQ(back.board->rows, session.board->rows);
  EXPECT_EQ(back.board->square_m, session.board->square_m);
  EXPECT_EQ(back.board->marker_m, session.board->marker_m);
  EXPECT_EQ(back.board->family, session.board->family);
  EXPECT_EQ(back.board->tag_order, TagOrder::kBottomLeft);
  EXPECT_TRUE(back.wand_markers_m.empty());
  EXPECT_TRUE(back.lframe_markers_m.empty());
  EXPECT_FALSE(back.focal_px.has_value());
}

TEST(SessionToml, WandLFrameAndIntrinsicsRoundTrip) {
  const fs::path dir = testing::TempDir();
  SessionConfig session;
  session.name = "wand";
  session.rate_hz = 120.0;
  session.cameras = {"cam_01", "cam_02"};
  session.wand_markers_m = {0.0, 0.12, 0.5};
  session.lframe_markers_m = {
      {0.0, 0.0, 0.012}, {0.2, 0.0, 0.012}, {0.45, 0.0, 0.012}, {0.0, 0.3, 0.012}};
  session.focal_px = 1187.5;
  WriteSessionToml(dir / "session.toml", session);
  const SessionConfig back = ReadSessionToml(dir / "session.toml");
  EXPECT_FALSE(back.board.has_value());
  EXPECT_EQ(back.wand_markers_m, session.wand_markers_m);
  EXPECT_EQ(back.lframe_markers_m, session.lframe_markers_m);
  ASSERT_TRUE(back.focal_px.has_value());
  EXPECT_EQ(*back.focal_px, 1187.5);
}

// [fill] (docs/gap_filling.md): methods in order, one longest gap for all or one per method.
TEST(SessionToml, FillTableRoundTripAndBadInput) {
  const fs::path dir = testing::TempDir();
  SessionConfig session;
  session.rate_hz = 120.0;
  session.cameras = {"cam_01", "cam_02"};
  session.fill = SessionFill{{"rigid", "model", "spline"}, {0.5, 1.0, 0.1}};
  WriteSessionToml(dir / "session.toml", session);
  const SessionConfig back = ReadSessionToml(dir / "session.toml");
  ASSERT_TRUE(back.fill.has_value());
  EXPECT_EQ(back.fill->methods, session.fill->methods);
  EXPECT_EQ(back.fill->max_gap_s, session.fill->max_gap_s);
  EXPECT_FALSE(ReadSessionToml(dir / "session.toml").subject.has_value());
  const std::string head = "[session]\nrate_hz = 100.0\ncameras = [\"a\", \"b\"]\n[fill]\n";
  const fs::path path = dir / "bad.toml";
  WriteText(path, head + "method = [\"spline\", \"model\"]\nmax_gap_s = [0.1, 0.2, 0.3]\n");
  ExpectInputError([&] { ReadSessionToml(path); }, path, "[fill].max_gap_s");
  WriteText(path, head + "method = [\"spline\"]\nmax_gap_s = [-0.1]\n");
  ExpectInputError([&] { ReadSessionToml(path); }, path, "[fill].max_gap_s");
  WriteText(path, head + "method = []\nmax_gap_s = [0.1]\n");
  ExpectInputError([&] { ReadSessionToml(path); }, path, "[fill].method");
}

TEST(SessionToml, SubjectTableRoundTripAndNeedsBothKeys) {
  const fs::path dir = testing::TempDir();
  SessionConfig session;
  session.rate_hz = 120.0;
  session.cameras = {"cam_01", "cam_02"};
  session.subject = SessionSubject{"humanoid", "static", {"hipfunc.c3d", "hipfunc2.trc"}};
  WriteSessionToml(dir / "session.toml", session);
  const SessionConfig back = ReadSessionToml(dir / "session.toml");
  ASSERT_TRUE(back.subject.has_value());
  EXPECT_EQ(back.subject->model, "humanoid");
  EXPECT_EQ(back.subject->static_take, "static");
  EXPECT_EQ(back.subject->functional, (std::vector<std::string>{"hipfunc.c3d", "hipfunc2.trc"}));
  std::ofstream(dir / "bad.toml") << "[session]\nrate_hz = 100.0\ncameras = [\"a\", \"b\"]\n"
                                     "[subject]\nmodel = \"cgm1\"\n";
  try {
    ReadSessionToml(dir / "bad.toml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("static"), std::string::npos) << e.what();
  }
}

// [[subject]] (docs/two_subjects.md): names, prefixes and files round trip; the defaults follow
// from the name; a single [subject] table still reads as before.
TEST(SessionToml, SubjectArrayRoundTripsWithDefaultsFromTheName) {
  const fs::path dir = testing::TempDir();
  SessionConfig session;
  session.rate_hz = 120.0;
  session.cameras = {"cam_01", "cam_02"};
  session.subjects = {
      {"humanoid", "static_S1", {}, "S1", "S1", "skeleton_S1.toml", "subject_S1.toml"},
      {"cgm1", "trials/s2.c3d", {"s2_hips.c3d"}, "S2", "Bob", "bob.toml", "bob_subject.toml"}};
  WriteSessionToml(dir / "session.toml", session);
  const SessionConfig back = ReadSessionToml(dir / "session.toml");
  EXPECT_FALSE(back.subject.has_value());
  ASSERT_EQ(back.subjects.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(back.subjects[k].name, session.subjects[k].name);
    EXPECT_EQ(back.subjects[k].prefix, session.subjects[k].prefix);
    EXPECT_EQ(back.subjects[k].model, session.subjects[k].model);
    EXPECT_EQ(back.subjects[k].static_take, session.subjects[k].static_take);
    EXPECT_EQ(back.subjects[k].skeleton, session.subjects[k].skeleton);
    EXPECT_EQ(back.subjects[k].measurements, session.subjects[k].measurements);
    EXPECT_EQ(back.subjects[k].functional, session.subjects[k].functional);
  }
  WriteText(dir / "short.toml",
            "[session]\nrate_hz = 100.0\ncameras = [\"a\", \"b\"]\n"
            "[[subject]]\nname = \"A\"\nmodel = \"cgm1\"\n"
            "[[subject]]\nname = \"B\"\nmodel = \"cgm1\"\n");
  const SessionConfig defaults = ReadSessionToml(dir / "short.toml");
  ASSERT_EQ(defaults.subjects.size(), 2u);
  EXPECT_EQ(defaults.subjects[1].prefix, "B");
  EXPECT_EQ(defaults.subjects[1].static_take, "static_B");
  EXPECT_EQ(defaults.subjects[1].skeleton, "skeleton_B.toml");
  EXPECT_EQ(defaults.subjects[1].measurements, "subject_B.toml");
  const SessionPaths paths(dir);
  EXPECT_EQ(paths.subject_results(defaults.subjects[1]), dir / "results" / "B");
}

TEST(SessionToml, SubjectArrayBadInputNamesTheTable) {
  const fs::path dir = testing::TempDir();
  const std::string head = "[session]\nrate_hz = 100.0\ncameras = [\"a\", \"b\"]\n";
  const std::string a = "[[subject]]\nname = \"A\"\nmodel = \"cgm1\"\n";
  WriteText(dir / "twice.toml", head + a + a);
  ExpectInputError([&] { ReadSessionToml(dir / "twice.toml"); }, dir / "twice.toml",
                   "[[subject]] 2.name");
  WriteText(dir / "colon.toml", head + "[[subject]]\nname = \"A:1\"\nmodel = \"cgm1\"\n");
  ExpectInputError([&] { ReadSessionToml(dir / "colon.toml"); }, dir / "colon.toml",
                   "[[subject]] 1.name");
  WriteText(dir / "prefix.toml",
            head + a + "[[subject]]\nname = \"B\"\nprefix = \"A\"\nmodel = \"cgm1\"\n");
  ExpectInputError([&] { ReadSessionToml(dir / "prefix.toml"); }, dir / "prefix.toml",
                   "[[subject]] 2.prefix");
  WriteText(dir / "model.toml", head + "[[subject]]\nname = \"A\"\n");
  ExpectInputError([&] { ReadSessionToml(dir / "model.toml"); }, dir / "model.toml",
                   "[[subject]] 1.model");
}

TEST(SessionToml, AprilGridTagOrder) {
  const fs::path path = testing::TempDir() / "board.toml";
  const std::string grid =
      "[board]\ntype = \"apriltag_grid\"\ncols = 6\nrows = 6\nsquare_m = 0.088\n"
      "marker_m = 0.0264\n";
  WriteText(path, grid);
  EXPECT_EQ(ReadBoardToml(path).tag_order, TagOrder::kTopLeft);  // the default
  WriteText(path, grid + "tag_order = \"bottom_left\"\n");
  const BoardConfig kalibr = ReadBoardToml(path);
  EXPECT_EQ(kalibr.tag_order, TagOrder::kBottomLeft);
  // Tag 0 sits in the bottom row of the print: its top-left corner (k = 3) at y = 5 pitches.
  EXPECT_NEAR(kalibr.CornersInBoard()[3].y(), 5 * (0.088 + 0.0264), 1e-12);
  EXPECT_NEAR(kalibr.CornersInBoard()[4 * 35 + 3].y(), 0.0, 1e-12);  // the last tag: top right
  const fs::path charuco = testing::TempDir() / "charuco.toml";
  BoardConfig legacy;
  legacy.legacy_pattern = true;
  WriteBoardToml(charuco, legacy);
  EXPECT_TRUE(ReadBoardToml(charuco).legacy_pattern);
  WriteBoardToml(charuco, BoardConfig());
  EXPECT_FALSE(ReadBoardToml(charuco).legacy_pattern);
  WriteText(path, grid + "tag_order = \"kalibr\"\n");
  ExpectInputError([&] { ReadBoardToml(path); }, path, "[board].tag_order");
}

TEST(SessionToml, BoardFileRoundTrip) {
  const fs::path dir = testing::TempDir();
  for (BoardType type : {BoardType::kCharuco, BoardType::kAprilTagGrid, BoardType::kChessboard}) {
    BoardConfig board;
    board.type = type;
    board.cols = 9;
    board.rows = 6;
    board.square_m = 0.025;
    board.marker_m = type == BoardType::kChessboard ? 0.0 : 0.0125;
    WriteBoardToml(dir / "board.toml", board);
    const BoardConfig back = ReadBoardToml(dir / "board.toml");
    EXPECT_EQ(back.type, type);
    EXPECT_EQ(back.cols, 9);
    EXPECT_EQ(back.square_m, 0.025);
    EXPECT_EQ(back.marker_m, board.marker_m);
  }
}

const char* kGood = R"([session]
name = "walk_01"
rate_hz = 240.0
frames = 2400
cameras = ["cam_01", "cam_02"]

[board]
type = "charuco"
cols = 7
rows = 5
square_m = 0.04
marker_m = 0.02
dictionary = "DICT_6X6_250"
)";

TEST(SessionToml, BadInputNamesFileAndPlace) {
  const fs::path path = testing::TempDir() / "session.toml";
  const auto read = [&] { ReadSessionToml(path); };
  const std::string good = kGood;
  WriteText(path, good);
  EXPECT_NO_THROW(ReadSessionToml(path));
  WriteText(path, good.substr(0, good.find("cameras") + 14));
  ExpectInputError(read, path, "line 5");
  WriteText(path, Replace(good, "frames = 2400\n", ""));
  EXPECT_EQ(ReadSessionToml(path).frames, 0);  // absent: as many as the capture holds
  WriteText(path, Replace(good, "frames = 2400", "frames = \"2400\""));
  ExpectInputError(read, path, "[session].frames");
  WriteText(path, Replace(good, "frames = 2400", "frames = -3"));
  ExpectInputError(read, path, "[session].frames");
  WriteText(path, Replace(good, "rate_hz = 240.0", "rate_hz = 0.0"));
  ExpectInputError(read, path, "[session].rate_hz");
  WriteText(path, Replace(good, "\"cam_02\"", "\"cam_01\""));
  ExpectInputError(read, path, "[session].cameras");
  WriteText(path, Replace(good, "\"cam_02\"", "2"));
  ExpectInputError(read, path, "[session].cameras");
  WriteText(path, Replace(good, "charuco", "circles"));
  ExpectInputError(read, path, "[board].type");
  WriteText(path, Replace(good, "marker_m = 0.02", "marker_m = 0.05"));
  ExpectInputError(read, path, "[board]");
  WriteText(path, Replace(good, "DICT_6X6_250", "DICT_6X6_251"));
  ExpectInputError(read, path, "unknown ArUco dictionary");
  // [board] is optional: a session with only rig.toml and capture/ needs none.
  WriteText(path, good.substr(0, good.find("[board]")));
  EXPECT_FALSE(ReadSessionToml(path).board.has_value());
  WriteText(path, Replace(good, "cols = 7\n", ""));
  ExpectInputError(read, path, "[board].cols");
  WriteText(path, good + "[wand]\nmarkers_m = [0.0, 0.5, 0.12]\n");
  ExpectInputError(read, path, "[wand].markers_m");
  WriteText(path, good + "[wand]\nmarkers_m = [0.0, 0.0]\n");
  ExpectInputError(read, path, "[wand].markers_m");
  WriteText(path, good + "[wand]\nmarkers_m = []\n");
  ExpectInputError(read, path, "[wand].markers_m");
  WriteText(path, good + "[lframe]\nmarkers_m = [[0, 0, 0], [0.2, 0, 0]]\n");
  ExpectInputError(read, path, "[lframe].markers_m");
  WriteText(path, good + "[lframe]\nmarkers_m = [[0, 0, 0], [0.2, 0, 0], [0.3, 0]]\n");
  ExpectInputError(read, path, "[lframe].markers_m");
  WriteText(path, good + "[intrinsics]\nfocal_px = -5.0\n");
  ExpectInputError(read, path, "[intrinsics].focal_px");
  WriteText(path, Replace(good, "frames = 2400", "frames = 2400\nimage_size = [1280]"));
  ExpectInputError(read, path, "[session].image_size");
}

}  // namespace
}  // namespace hamilton
