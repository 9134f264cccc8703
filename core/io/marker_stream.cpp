#include "core/io/marker_stream.h"

#include "core/error.h"
#include "core/io/c3d.h"
#include "core/io/c3d_point_kinds.h"
#include "core/io/c3d_stream.h"
#include "core/io/text_lines.h"
#include "core/io/trc_stream.h"

namespace hamilton {

MarkerStreamReader::MarkerStreamReader(const std::filesystem::path& path, bool markers_only) {
  const std::string ext = ToLower(path.extension().string());
  if (ext == ".c3d") {
    c3d_ = std::make_unique<C3dStreamReader>(path);
    const MarkerTrajectories shape = C3dToTrajectories(c3d_->metadata());
    labels_ = shape.labels;
    rate_hz_ = shape.rate_hz;
    num_frames_ = c3d_->num_frames();
    select_ = markers_only;
    if (select_) {
      kept_ = C3dMarkerIndices(c3d_->metadata());
      labels_.clear();
      for (int m : kept_) labels_.push_back(shape.labels[m]);
    }
  } else if (ext == ".trc") {
    trc_ = std::make_unique<TrcStreamReader>(path);
    labels_ = trc_->labels();
    rate_hz_ = trc_->rate_hz();
  } else {
    throw InputError(path.string(), "",
                     "unknown marker file type '" + ext + "' (expected .c3d or .trc)");
  }
}

MarkerStreamReader::~MarkerStreamReader() = default;

MarkerTrajectories MarkerStreamReader::Read(int max_frames) {
  if (trc_) return trc_->Read(max_frames);
  MarkerTrajectories chunk = c3d_->Read(max_frames);
  return select_ ? SelectMarkers(chunk, kept_) : chunk;
}

}  // namespace hamilton
