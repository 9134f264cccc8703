// C3dFile <-> MarkerTrajectories (metres in memory, the file's POINT:UNITS on disk).

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/error.h"
#include "core/io/c3d.h"
#include "core/io/c3d_internal.h"

namespace hamilton {

namespace {

constexpr size_t kMaxStringsPerParameter = 255;  // a C3D dimension is one byte

// Metres per unit of POINT:UNITS.
double MetresPerUnit(const std::string& units) {
  using c3d_internal::EqualsIgnoreCase;
  if (EqualsIgnoreCase(units, "mm")) return 1e-3;
  if (EqualsIgnoreCase(units, "cm")) return 1e-2;
  if (EqualsIgnoreCase(units, "m")) return 1.0;
  throw InputError("", "POINT:UNITS",
                   "unsupported point units \"" + units + "\" (expected mm, cm or m)");
}

// NAME, NAME2, NAME3 … of at most 255 strings each.
void SetStringsWithContinuations(C3dFile& file, const std::string& group, const std::string& base,
                                 const std::vector<std::string>& values) {
  size_t k = 1;
  for (size_t begin = 0; begin == 0 || begin < values.size();
       begin += kMaxStringsPerParameter, ++k) {
    const size_t end = std::min(values.size(), begin + kMaxStringsPerParameter);
    const std::vector<std::string> chunk(values.begin() + static_cast<long>(begin),
                                         values.begin() + static_cast<long>(end));
    file.Set(group, C3dParameter::Strings(k == 1 ? base : base + std::to_string(k), chunk));
    if (end == values.size()) break;
  }
}

void CheckTrajectories(const MarkerTrajectories& t) {
  const size_t n = static_cast<size_t>(std::max(t.num_frames, 0)) * t.labels.size();
  CheckArgument(t.num_frames >= 0, "MarkerTrajectories: negative num_frames");
  CheckArgument(t.positions.size() == n && t.residuals.size() == n && t.camera_masks.size() == n,
                "MarkerTrajectories: positions, residuals and camera_masks must hold num_frames x "
                "labels.size() samples");
  CheckArgument(t.labels.size() <= 0xFFFF, "C3D: more than 65535 markers");
  CheckArgument(std::isfinite(t.rate_hz) && t.rate_hz >= 0.0, "C3D: rate_hz must be finite");
  CheckArgument(t.first_frame >= 0, "C3D: negative first_frame");
  for (const std::string& label : t.labels)
    CheckArgument(label.size() <= 255, "C3D: marker label longer than 255 characters");
}

}  // namespace

MarkerTrajectories C3dToTrajectories(const C3dFile& file) {
  const double metres = MetresPerUnit(file.PointUnits());
  MarkerTrajectories t;
  t.rate_hz = file.PointRateHz();
  t.first_frame = std::max(file.first_frame - 1, 0);  // C3D counts frames from 1
  t.labels = file.PointLabels();
  for (size_t m = 0; m < t.labels.size(); ++m)
    if (t.labels[m].empty()) t.labels[m] = std::string("P").append(std::to_string(m + 1));
  // Filled in one pass over reserved memory (what MarkerTrajectories::Resize would give).
  t.num_frames = file.num_frames;
  const size_t n = file.points.size();
  t.positions.reserve(n);
  t.residuals.reserve(n);
  t.camera_masks.reserve(n);
  c3d_internal::AdviseHugePages(t.positions.data(), n * sizeof(Eigen::Vector3d));
  c3d_internal::AdviseHugePages(t.residuals.data(), n * sizeof(float));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (size_t i = 0; i < n; ++i) {
    const C3dPoint& p = file.points[i];
    if (p.Valid()) {
      t.positions.emplace_back(p.x * metres, p.y * metres, p.z * metres);
      t.residuals.push_back(static_cast<float>(p.residual * metres));
      t.camera_masks.push_back(p.camera_mask);
    } else {
      t.positions.emplace_back(nan, nan, nan);
      t.residuals.push_back(-1.0f);
      t.camera_masks.push_back(0);
    }
  }
  return t;
}

float C3dMaxResidualMm(const MarkerTrajectories& t) {
  CheckTrajectories(t);
  float max_residual_mm = 0.0f;
  const size_t n = t.positions.size();
  for (size_t i = 0; i < n; ++i) {
    if (!(t.residuals[i] >= 0.0f)) continue;
    if (!t.positions[i].allFinite())
      throw std::invalid_argument(
          "C3D: a valid sample (residual >= 0) with a position that is not finite");
    if (!std::isfinite(t.residuals[i]))
      throw std::invalid_argument("C3D: a residual that is not finite");
    max_residual_mm = std::max(max_residual_mm, t.residuals[i] * 1000.0f);
  }
  return max_residual_mm;
}

C3dFile C3dMetadataFromTrajectories(const MarkerTrajectories& t, int num_frames,
                                    float max_residual_mm) {
  CheckTrajectories(t);
  CheckArgument(num_frames >= 0, "C3dMetadataFromTrajectories: negative frame count");
  C3dFile file;
  file.processor = C3dProcessor::kIntel;
  file.scale = -std::max(0.01f, max_residual_mm / 255.0f);
  file.frame_rate_hz = static_cast<float>(t.rate_hz);
  file.first_frame = t.first_frame + 1;
  file.num_frames = num_frames;
  file.num_points = t.num_markers();
  const auto u16 = [](long long v) {
    return static_cast<int16_t>(static_cast<uint16_t>(std::clamp<long long>(v, 0, 0xFFFF)));
  };
  file.Set("POINT", C3dParameter::Int16s("USED", {u16(file.num_points)}));
  file.Set("POINT", C3dParameter::Floats("SCALE", {file.scale}));
  file.Set("POINT", C3dParameter::Floats("RATE", {file.frame_rate_hz}));
  file.Set("POINT", C3dParameter::Int16s("DATA_START", {0}));  // set by the writer
  file.Set("POINT", C3dParameter::Int16s("FRAMES", {u16(file.num_frames)}));
  file.Set("POINT", C3dParameter::Strings("UNITS", {"mm"}, true));
  SetStringsWithContinuations(file, "POINT", "LABELS", t.labels);
  SetStringsWithContinuations(file, "POINT", "DESCRIPTIONS",
                              std::vector<std::string>(t.labels.size(), ""));
  file.Set("ANALOG", C3dParameter::Int16s("USED", {0}));
  file.Set("ANALOG", C3dParameter::Floats("RATE", {file.frame_rate_hz}));
  file.Set("MANUFACTURER", C3dParameter::Strings("COMPANY", {"Hamilton"}, true));
  file.Set("MANUFACTURER", C3dParameter::Strings("SOFTWARE", {"hamilton"}, true));
  return file;
}

C3dFile C3dFromTrajectories(const MarkerTrajectories& t) {
  C3dFile file = C3dMetadataFromTrajectories(t, t.num_frames, C3dMaxResidualMm(t));
  const size_t n = t.positions.size();
  file.points.resize(n);
  for (size_t i = 0; i < n; ++i) {
    C3dPoint& p = file.points[i];
    if (!(t.residuals[i] >= 0.0f)) continue;  // missing: zeros, residual -1
    const Eigen::Vector3d mm = t.positions[i] * 1000.0;
    p.x = static_cast<float>(mm.x());
    p.y = static_cast<float>(mm.y());
    p.z = static_cast<float>(mm.z());
    p.residual = t.residuals[i] * 1000.0f;
    p.camera_mask = static_cast<uint8_t>(t.camera_masks[i] & 0x7F);
  }
  return file;
}

double C3dPointMetresPerUnit(const C3dFile& file) { return MetresPerUnit(file.PointUnits()); }

MarkerTrajectories ReadC3dTrajectories(const std::filesystem::path& path) {
  const C3dFile file = ReadC3d(path);
  try {
    return C3dToTrajectories(file);
  } catch (const InputError& e) {
    if (!e.file().empty()) throw;
    // Name the file in errors about its parameters.
    const std::string what = e.what();
    const std::string prefix = e.place() + ": ";
    throw InputError(path.string(), e.place(),
                     what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what);
  }
}

void WriteC3dTrajectories(const std::filesystem::path& path,
                          const MarkerTrajectories& trajectories) {
  WriteC3d(path, C3dFromTrajectories(trajectories));
}

}  // namespace hamilton
