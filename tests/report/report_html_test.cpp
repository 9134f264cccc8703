#include "report/report_html.h"

#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "tests/testing.h"

namespace hamilton::report {
namespace {

namespace fs = std::filesystem;

fs::path FakeWeb(const fs::path& dir, const std::string& script) {
  const fs::path web = dir / "web";
  fs::create_directories(web);
  std::ofstream(web / "report.js") << script;
  std::ofstream(web / "report.css") << "body{color:red}";
  return web;
}

Report SmallReport() {
  Report report;
  report.title = "A <b> title";
  Section section{"s", "Section", {"a note"}, {}, {}, {}, {}, {}};
  section.charts.push_back({"c", "mm", {0.0f, 1.0f}, {"a"}, {{1.0f, 2.0f}}});
  report.sections.push_back(section);
  report.scene.num_frames = 1;
  report.scene.marker_labels = {"M1"};
  report.scene.marker_segments = {-1};
  report.scene.marker_positions = {1.0f, 2.0f, 3.0f};
  report.scene.marker_residuals_mm = {0.5f};
  return report;
}

TEST(ReportToJson, HoldsTheSectionsAndTheSceneArraysAsBase64) {
  const std::string json = ReportToJson(SmallReport()) + TracksToJson(SmallReport().scene);
  EXPECT_NE(json.find(R"("title":"A \u003cb> title")"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("notes":["a note"])"), std::string::npos);
  // The marker at (1, 2, 3) m: 60000 in units of 0.1 mm.
  EXPECT_NE(
      json.find(
          R"("markers":{"frames":1,"points":1,"chunk_frames":2400,"chunks":[{"frames":1,"checksum":60000,"data":")"),
      std::string::npos)
      << json;
  // The chart's time 0, 1 s as little-endian Float32.
  EXPECT_NE(json.find(R"("time_s":"AAAAAAAAgD8=")"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("json":null)"), std::string::npos);
}

TEST(WriteReportHtml, InlinesTheScriptTheStyleAndTheData) {
  const fs::path dir = testing::TempDir();
  const fs::path web = FakeWeb(dir, "console.log('hamilton');");
  const fs::path out = dir / "report" / "index.html";
  WriteReportHtml(out, SmallReport(), web);
  const std::string html = ReadFileToString(out);
  EXPECT_NE(html.find("<title>A &lt;b&gt; title</title>"), std::string::npos);
  EXPECT_NE(html.find("console.log('hamilton');"), std::string::npos);
  EXPECT_NE(html.find("body{color:red}"), std::string::npos);
  EXPECT_NE(html.find("<script type=\"application/json\" id=\"hamilton-data\">{"),
            std::string::npos);
  // The tracks after the script, so that it runs while they are parsed.
  EXPECT_GT(html.find("<script type=\"application/json\" id=\"hamilton-tracks\">{"),
            html.find("console.log('hamilton');"));
  EXPECT_EQ(html.find("src="), std::string::npos);  // nothing loaded from elsewhere
}

TEST(WriteReportHtml, NamesAMissingBundle) {
  const fs::path dir = testing::TempDir();
  const fs::path out = dir / "index.html";
  try {
    WriteReportHtml(out, SmallReport(), dir / "nowhere");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("report.js"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(WriteReportHtml, RefusesAScriptThatWouldCloseItsElement) {
  const fs::path dir = testing::TempDir();
  const fs::path web = FakeWeb(dir, "var s = '</script>';");
  EXPECT_THROW(WriteReportHtml(dir / "index.html", SmallReport(), web), InputError);
}

}  // namespace
}  // namespace hamilton::report
