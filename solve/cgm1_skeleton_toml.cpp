#include "solve/cgm1_skeleton_toml.h"

#include <ostream>

#include <Eigen/Geometry>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/text_io.h"
#include "core/io/toml_util.h"

namespace hamilton {

namespace {

using toml_util::Float;
using toml_util::Table;
constexpr double kMm = 1e-3;

void Key(std::ostream& out, const std::string& key, double value) {
  out << key << " = " << Float(value) << "\n";
}

void WriteSide(std::ostream& out, const std::string& s, const Cgm1Side& side) {
  Key(out, s + "LegLength", side.leg_length_m / kMm);
  Key(out, s + "AsisTrocanterDistance", side.asis_trochanter_m / kMm);
  Key(out, s + "KneeWidth", side.knee_width_m / kMm);
  Key(out, s + "AnkleWidth", side.ankle_width_m / kMm);
  Key(out, s + "TibialTorsion", side.tibial_torsion_rad);
  Key(out, s + "ThighRotation", side.thigh_rotation_rad);
  Key(out, s + "ShankRotation", side.shank_rotation_rad);
  Key(out, s + "SoleDelta", side.sole_delta_m / kMm);
  out << s << "FlatFoot = " << (side.flat_foot ? "true" : "false") << "\n";
  Key(out, s + "ShoulderOffset", side.shoulder_offset_m / kMm);
  Key(out, s + "ElbowWidth", side.elbow_width_m / kMm);
  Key(out, s + "WristWidth", side.wrist_width_m / kMm);
  Key(out, s + "HandThickness", side.hand_thickness_m / kMm);
}

void WriteComputed(std::ostream& out, const std::string& s, const Cgm1Side& side) {
  Key(out, s + "StaticPlantFlex", side.static_plantar_flexion_rad);
  Key(out, s + "StaticRotOff", side.static_rotation_offset_rad);
  Key(out, s + "AnkleAbAdd", side.ankle_abadd_rad);
  out << s << "HipCentreInPelvis = " << toml_util::FloatArray(side.hip_centre_in_pelvis.data(), 3)
      << "\n";
}

void ReadSide(const Table& subject, const Table& computed, const std::string& s, bool is_left,
              Cgm1Side* side) {
  side->leg_length_m = subject.Double(s + "LegLength") * kMm;
  side->asis_trochanter_m = subject.Double(s + "AsisTrocanterDistance") * kMm;
  side->knee_width_m = subject.Double(s + "KneeWidth") * kMm;
  side->ankle_width_m = subject.Double(s + "AnkleWidth") * kMm;
  side->tibial_torsion_rad = subject.Double(s + "TibialTorsion");
  side->thigh_rotation_rad = subject.OptionalDouble(s + "ThighRotation").value_or(0.0);
  side->shank_rotation_rad = subject.OptionalDouble(s + "ShankRotation").value_or(0.0);
  side->sole_delta_m = subject.OptionalDouble(s + "SoleDelta").value_or(0.0) * kMm;
  side->flat_foot = subject.OptionalBool(s + "FlatFoot").value_or(false);
  side->shoulder_offset_m = subject.OptionalDouble(s + "ShoulderOffset").value_or(0.0) * kMm;
  side->elbow_width_m = subject.OptionalDouble(s + "ElbowWidth").value_or(0.0) * kMm;
  side->wrist_width_m = subject.OptionalDouble(s + "WristWidth").value_or(0.0) * kMm;
  side->hand_thickness_m = subject.OptionalDouble(s + "HandThickness").value_or(0.0) * kMm;
  side->static_plantar_flexion_rad = computed.Double(s + "StaticPlantFlex");
  side->static_rotation_offset_rad = computed.Double(s + "StaticRotOff");
  side->ankle_abadd_rad = computed.OptionalDouble(s + "AnkleAbAdd").value_or(0.0);  // older files
  // Inverse of the sign convention of ComputeCgm1FootOffsets: R_y(-plantar) R_x(-+rotation).
  const double y = -side->static_plantar_flexion_rad;
  const double x = is_left ? -side->static_rotation_offset_rad : side->static_rotation_offset_rad;
  side->foot_offset = (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(x, Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
  const std::vector<double> hip = computed.Doubles(s + "HipCentreInPelvis");
  if (hip.size() != 3) computed.Fail(s + "HipCentreInPelvis", "want 3 numbers (metres)");
  side->hip_centre_in_pelvis = Eigen::Vector3d(hip[0], hip[1], hip[2]);
}

}  // namespace

void WriteCgm1SkeletonToml(const std::filesystem::path& path, const Cgm1SkeletonFile& file) {
  WriteFileAtomically(path, [&file](std::ostream& out) {
    const Cgm1Subject& s = file.subject;
    out << "# A subject calibrated by hamilton calibrate-subject (docs/models.md).\n";
    out << "[model]\nname = " << toml_util::Quote(file.model) << "\n";
    out << "static = " << toml_util::Quote(file.static_trial) << "\n\n";
    out << "[subject]  # the measurements used: Vicon's names, mm and rad\n";
    Key(out, "MarkerDiameter", s.marker_diameter_m / kMm);
    Key(out, "InterAsisDistance", s.inter_asis_m / kMm);
    out << "HeadFlat = " << (s.head_flat ? "true" : "false") << "\n";
    WriteSide(out, "Left", s.left);
    WriteSide(out, "Right", s.right);
    out << "\n[computed]  # from the static trial: rad; hip centres in the pelvis frame, m\n";
    Key(out, "HeadOffset", s.head_offset_rad);
    WriteComputed(out, "Left", s.left);
    WriteComputed(out, "Right", s.right);
    if (!s.functional_centres.empty()) {
      out << "\n[functional]  # SCoRE joint centres in their parent segment's frame, m\n";
      for (const auto& [point, centre] : s.functional_centres)
        out << point << " = " << toml_util::FloatArray(centre.data(), 3) << "\n";
    }
    if (file.rigid.skeleton.segments.empty()) return;
    out << "\n# IK mode: the static pose as a rigid skeleton, and each model segment's anatomical\n"
           "# axes (rows: x, y, z) in the frame of the rigid segment that carries it.\n";
    for (const AnatomicalAttachment& a : file.rigid.anatomical) {
      out << "[[anatomical]]\nsegment = " << toml_util::Quote(a.segment)
          << "\nrigid = " << toml_util::Quote(a.rigid) << "\naxes = [";
      for (int r = 0; r < 3; ++r) {
        const Eigen::Vector3d row = a.axes.row(r).transpose();
        out << (r ? ", " : "") << toml_util::FloatArray(row.data(), 3);
      }
      out << "]\n\n";
    }
    out << SkeletonTomlText(file.rigid.skeleton);
  });
}

Cgm1SkeletonFile ReadCgm1SkeletonToml(const std::filesystem::path& path) {
  const std::string name = path.string();
  const toml::table doc = toml_util::ParseFile(path);
  const Table root(doc, name, "");
  const Table model = root.SubTable("model");
  Cgm1SkeletonFile out;
  out.model = model.String("name");
  out.static_trial = model.OptionalString("static").value_or("");
  const Table subject = root.SubTable("subject");
  const Table computed = root.SubTable("computed");
  out.subject.marker_diameter_m = subject.Double("MarkerDiameter") * kMm;
  out.subject.inter_asis_m = subject.Double("InterAsisDistance") * kMm;
  out.subject.head_flat = subject.OptionalBool("HeadFlat").value_or(false);
  out.subject.head_offset_rad = computed.OptionalDouble("HeadOffset").value_or(0.0);
  ReadSide(subject, computed, "Left", true, &out.subject.left);
  ReadSide(subject, computed, "Right", false, &out.subject.right);
  if (const std::optional<Table> functional = root.OptionalSubTable("functional"))
    for (const auto& [key, value] : functional->table()) {
      const std::string point(key.str());
      const std::vector<double> c = functional->Doubles(point);
      if (c.size() != 3) functional->Fail(point, "want 3 numbers (metres)");
      out.subject.functional_centres[point] = Eigen::Vector3d(c[0], c[1], c[2]);
    }
  if (!root.Has("segment")) return out;
  out.rigid.skeleton = ReadSkeletonToml(path);
  for (const Table& t : toml_util::TablesOf(root, "anatomical")) {
    AnatomicalAttachment a;
    a.segment = t.String("segment");
    a.rigid = t.String("rigid");
    if (!out.rigid.skeleton.FindSegment(a.rigid)) t.Fail("rigid", "no such [[segment]]");
    const std::vector<std::vector<double>> rows = t.DoubleRows("axes");
    if (rows.size() != 3) t.Fail("axes", "want 3 rows of 3 numbers");
    for (int r = 0; r < 3; ++r) {
      if (rows[r].size() != 3) t.Fail("axes", "want 3 rows of 3 numbers");
      a.axes.row(r) = Eigen::Vector3d(rows[r][0], rows[r][1], rows[r][2]).transpose();
    }
    out.rigid.anatomical.push_back(a);
  }
  return out;
}

std::optional<std::string> SkeletonModelName(const std::filesystem::path& path) {
  const toml::table doc = toml_util::ParseFile(path);
  const Table root(doc, path.string(), "");
  const std::optional<Table> model = root.OptionalSubTable("model");
  if (!model) return std::nullopt;
  return model->String("name");
}

}  // namespace hamilton
