#include "synthetic/capture_artifacts.h"

#include <algorithm>
#include <string>

#include "core/io/atomic_file.h"
#include "core/io/csv.h"
#include "synthetic/capture.h"

namespace hamilton {

std::vector<LongOcclusion> ScheduleLongOcclusions(int count, int min_frames, int max_frames,
                                                  int num_markers, int num_cameras, int num_frames,
                                                  Rng* rng) {
  std::vector<LongOcclusion> occlusions;
  const int earliest = num_frames / 4;
  if (count <= 0 || num_markers <= 0 || num_cameras <= 0 || num_frames - earliest < 2)
    return occlusions;
  for (int i = 0; i < count; ++i) {
    LongOcclusion o;
    o.marker = rng->UniformInt(num_markers);
    o.camera = rng->UniformInt(num_cameras);
    const int length = std::clamp(min_frames + rng->UniformInt(max_frames - min_frames + 1), 1,
                                  num_frames - earliest);
    o.first_frame = earliest + rng->UniformInt(num_frames - earliest - length + 1);
    o.last_frame = o.first_frame + length - 1;
    occlusions.push_back(o);
  }
  return occlusions;
}

bool HiddenByLongOcclusion(const std::vector<LongOcclusion>& occlusions, int camera, int marker,
                           int frame) {
  for (const LongOcclusion& o : occlusions)
    if (o.marker == marker && o.camera != camera && frame >= o.first_frame && frame <= o.last_frame)
      return true;
  return false;
}

std::vector<std::vector<Centroid>> GenerateCaptureReflections(const Rig& rig, int per_camera,
                                                              double radius_px, uint64_t seed) {
  Rng rng = Rng::Stream(seed, "capture_reflections");
  MarkerBlobOptions options;
  options.reflections_per_camera = per_camera;
  options.reflection_radius_px = radius_px;
  std::vector<std::vector<Centroid>> reflections;
  for (const Camera& camera : rig.cameras)
    reflections.push_back(GenerateReflections(camera, options, &rng));
  return reflections;
}

void AddReflectionBlobs(const std::vector<Centroid>& reflections, double presence, int source,
                        Rng* rng, std::vector<ImageBlob>* blobs) {
  for (const Centroid& r : reflections)
    if (rng->Bernoulli(presence)) blobs->push_back({r.pixel, r.radius, source});
}

namespace {

const char* KindName(int source) {
  if (source >= 0) return "marker";
  if (source == kGhostCentroid) return "ghost";
  if (source == kReflectionCentroid) return "reflection";
  return "merged";
}

}  // namespace

void WriteCentroidKindsCsv(const std::filesystem::path& path, const Skeleton& skeleton,
                           const std::vector<std::vector<int>>& sources) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    std::string text = "frame,index,kind,marker\n";
    for (size_t frame = 0; frame < sources.size(); ++frame)
      for (size_t row = 0; row < sources[frame].size(); ++row) {
        const int source = sources[frame][row];
        csv::AppendInt(text, static_cast<long long>(frame));
        text += ',';
        csv::AppendInt(text, static_cast<long long>(row));
        text += ',';
        text += KindName(source);
        text += ',';
        if (source >= 0) text += skeleton.markers[source].name;
        text += '\n';
      }
    out << text;
  });
}

}  // namespace hamilton
