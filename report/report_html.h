#pragma once
// Writes a Report as one self-contained HTML page: the bundled JavaScript and CSS of
// report/web (three.js, uPlot and the page's own code) inlined, and the data as one JSON object
// whose chart series are base64 little-endian Float32 (bytes for the status grids). The page needs
// no network and no other file, so it can be moved or mailed. The 3D scene's tracks, every frame,
// go in the compact form of report/track_codec.h.

#include <filesystem>
#include <string>

#include "report/report_data.h"

namespace hamilton::report {

// The report's data as the JSON object the page reads first (layout in docs/report.md): all but
// the scene's point tracks.
std::string ReportToJson(const Report& report);
// The scene's point tracks, every frame (report/track_codec.h), as the JSON object that follows
// the script in the page: the script builds the page and the 3D view (whose shaders compile in
// the GPU process meanwhile) while the browser is still parsing the tracks.
std::string TracksToJson(const Scene& scene);

// Writes `path` atomically from report.js and report.css in `web_dir` (the build puts them next to
// the hamilton binary, in report_web/). Throws InputError naming the missing file when `web_dir`
// does not hold them.
void WriteReportHtml(const std::filesystem::path& path, const Report& report,
                     const std::filesystem::path& web_dir);

}  // namespace hamilton::report
