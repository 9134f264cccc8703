#include "synthetic/bvh_motion.h"

#include <cmath>
#include <map>

#include "core/error.h"
#include "core/rotation/interpolation.h"
#include "synthetic/motion.h"

namespace hamilton {

namespace {

// Humanoid segment -> BVH joint names, in order of preference. The names cover the CMU conversions
// (cgspeed: LeftHip, LeftKnee, LeftCollar, LeftShoulder = upper arm, ...) and the MotionBuilder /
// Daz naming (LeftUpLeg, LeftLeg, LeftShoulder = clavicle, LeftArm, ...). A BVH joint is used once:
// the clavicle takes LeftCollar when present, so LeftShoulder is then the upper arm.
const std::vector<std::pair<std::string, std::vector<std::string>>>& JointMap() {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> map = {
      {"pelvis", {"Hips", "hip", "Hip", "pelvis"}},
      {"spine_lower", {"lowerback", "LowerBack", "abdomen"}},
      {"spine_upper", {"Chest", "Spine", "chest"}},
      {"thorax", {"Chest2", "Spine1"}},
      {"neck", {"lowerneck", "Neck", "neck"}},
      {"head", {"Head", "head"}},
      {"clavicle_l", {"LeftCollar", "LeftShoulder", "lCollar"}},
      {"upperarm_l", {"LeftArm", "LeftShoulder", "LeftUpArm", "lShldr"}},
      {"forearm_l", {"LeftForeArm", "LeftElbow", "LeftLowArm", "lForeArm"}},
      {"hand_l", {"LeftHand", "LeftWrist", "lHand"}},
      {"clavicle_r", {"RightCollar", "RightShoulder", "rCollar"}},
      {"upperarm_r", {"RightArm", "RightShoulder", "RightUpArm", "rShldr"}},
      {"forearm_r", {"RightForeArm", "RightElbow", "RightLowArm", "rForeArm"}},
      {"hand_r", {"RightHand", "RightWrist", "rHand"}},
      {"thigh_l", {"LeftUpLeg", "LeftHip", "LeftUpperLeg", "lThigh"}},
      {"shank_l", {"LeftLeg", "LeftKnee", "LeftLowLeg", "lShin"}},
      {"foot_l", {"LeftFoot", "LeftAnkle", "lFoot"}},
      {"toes_l", {"LeftToeBase", "LeftToe"}},
      {"thigh_r", {"RightUpLeg", "RightHip", "RightUpperLeg", "rThigh"}},
      {"shank_r", {"RightLeg", "RightKnee", "RightLowLeg", "rShin"}},
      {"foot_r", {"RightFoot", "RightAnkle", "rFoot"}},
      {"toes_r", {"RightToeBase", "RightToe"}},
  };
  return map;
}

// BVH (Y up, facing +Z, left +X) to world (Z up, facing +Y, left -X): (x, y, z) -> (-x, z, y).
Eigen::Matrix3d WorldFromBvh() {
  Eigen::Matrix3d a;
  a << -1, 0, 0, 0, 0, 1, 0, 1, 0;
  return a;
}

// The smallest rotation turning direction u onto direction v (identity when either is zero).
Eigen::Quaterniond MinimalRotation(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  if (u.norm() < 1e-12 || v.norm() < 1e-12) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond::FromTwoVectors(u, v).normalized();
}

// Humanoid segment -> BVH joint index (-1: none), by the names of JointMap().
std::vector<int> MapJoints(const BvhMotion& bvh, const Skeleton& skeleton) {
  std::map<std::string, int> joint_index;
  for (size_t j = 0; j < bvh.joints.size(); ++j)
    if (!bvh.joints[j].end_site) joint_index.emplace(bvh.joints[j].name, static_cast<int>(j));
  std::vector<int> joint_of(skeleton.segments.size(), -1);
  std::vector<bool> used(bvh.joints.size(), false);
  for (const auto& [segment_name, candidates] : JointMap()) {
    const std::optional<int> s = skeleton.FindSegment(segment_name);
    if (!s) continue;
    for (const std::string& name : candidates) {
      auto it = joint_index.find(name);
      if (it == joint_index.end() || used[it->second]) continue;
      joint_of[*s] = it->second;
      used[it->second] = true;
      break;
    }
  }
  return joint_of;
}

// Rest positions of the BVH joints (all channels zero), in the file's axes and units.
std::vector<Eigen::Vector3d> BvhRestPositions(const BvhMotion& bvh) {
  std::vector<Eigen::Vector3d> rest(bvh.joints.size());
  for (size_t j = 0; j < bvh.joints.size(); ++j)
    rest[j] = (bvh.joints[j].parent >= 0 ? rest[bvh.joints[j].parent] : Eigen::Vector3d::Zero()) +
              bvh.joints[j].offset;
  return rest;
}

// The child of segment s along the body's main chain: not a side branch of the thorax (clavicles)
// or of the pelvis (thighs), i.e. the spine's or the limb's next segment; -1 for a leaf.
int MainChild(const Skeleton& skeleton, int s) {
  for (size_t c = 1; c < skeleton.segments.size(); ++c) {
    if (skeleton.segments[c].parent != s) continue;
    const std::string& name = skeleton.segments[c].name;
    if (name.find("clavicle") == 0 || name.find("thigh") == 0) continue;
    return static_cast<int>(c);
  }
  return -1;
}

// Rest corrections C_s (world axes): the smallest rotation turning our rest bone direction onto
// the BVH's rest bone direction of the mapped joint. Identity for the root and unmapped segments.
std::vector<Eigen::Quaterniond> RestCorrections(const BvhMotion& bvh, const Skeleton& skeleton,
                                                const std::vector<int>& joint_of) {
  const std::vector<Eigen::Vector3d> rest = BvhRestPositions(bvh);
  const Eigen::Matrix3d A = WorldFromBvh();
  const std::vector<Rigid3d> rest_frames =
      ForwardKinematics(skeleton, SkeletonPose::Rest(skeleton));
  const int num_segments = static_cast<int>(skeleton.segments.size());
  const int num_joints = static_cast<int>(bvh.joints.size());
  std::vector<Eigen::Quaterniond> correction(num_segments, Eigen::Quaterniond::Identity());
  for (int s = 1; s < num_segments; ++s) {
    const int b = joint_of[s];
    if (b < 0) continue;
    // Down the main chain to the first mapped segment whose BVH joint is apart from b (CMU's
    // lowerneck sits where Chest2 ends, so the thorax looks through it to the head).
    Eigen::Vector3d ours = Eigen::Vector3d::Zero(), theirs = Eigen::Vector3d::Zero();
    for (int c = MainChild(skeleton, s); c >= 0; c = MainChild(skeleton, c)) {
      if (joint_of[c] < 0) continue;
      ours = rest_frames[c].translation - rest_frames[s].translation;
      theirs = A * (rest[joint_of[c]] - rest[b]);
      if (theirs.norm() > 1e-9 && ours.norm() > 1e-9) break;
    }
    if (theirs.norm() <= 1e-9) {
      // A leaf (head, hand, toes): the furthest descendant of the BVH joint, and a fixed direction
      // of ours (along the arm for the hand, forward for the toes, up for the head).
      const std::string& name = skeleton.segments[s].name;
      if (name.find("hand") == 0)
        ours = Eigen::Vector3d(name.back() == 'l' ? -1.0 : 1.0, 0.0, 0.0);
      else if (name.find("toes") == 0)
        ours = Eigen::Vector3d::UnitY();
      else
        ours = Eigen::Vector3d::UnitZ();
      for (int j = b + 1; j < num_joints; ++j) {
        int a = bvh.joints[j].parent;
        while (a >= 0 && a != b) a = bvh.joints[a].parent;
        if (a == b && (rest[j] - rest[b]).norm() > theirs.norm()) theirs = A * (rest[j] - rest[b]);
      }
    }
    correction[s] = MinimalRotation(ours, theirs);
  }
  return correction;
}

// One BVH frame as local rotations of the humanoid (root: world rotation).
std::vector<Eigen::Quaterniond> ConvertFrame(const BvhMotion& bvh, int frame,
                                             const Skeleton& skeleton,
                                             const std::vector<int>& joint_of,
                                             const std::vector<Eigen::Quaterniond>& correction) {
  const Eigen::Quaterniond qA(WorldFromBvh());
  std::vector<Eigen::Quaterniond> world(bvh.joints.size());
  for (size_t j = 0; j < bvh.joints.size(); ++j)
    world[j] =
        (bvh.joints[j].parent >= 0 ? world[bvh.joints[j].parent] : Eigen::Quaterniond::Identity()) *
        bvh.rotations[frame][j];
  const size_t num_segments = skeleton.segments.size();
  std::vector<Eigen::Quaterniond> ours(num_segments), local(num_segments);
  for (size_t s = 0; s < num_segments; ++s) {
    const int parent = skeleton.segments[s].parent;
    if (joint_of[s] >= 0)
      ours[s] = (qA * world[joint_of[s]] * qA.conjugate() * correction[s]).normalized();
    else
      ours[s] = parent >= 0 ? ours[parent] : Eigen::Quaterniond::Identity();
    local[s] = parent >= 0 ? (ours[parent].conjugate() * ours[s]).normalized() : ours[s];
  }
  return local;
}

// The file's motion over its frames [first, last] as splines of the humanoid's local rotations
// and a polyline of the root translation (metres, world).
class ConvertedMotion {
 public:
  ConvertedMotion(const BvhMotion& bvh, const Skeleton& skeleton, const std::vector<int>& joint_of,
                  const std::vector<Eigen::Quaterniond>& correction, double scale, int first,
                  int last, const Eigen::Vector2d& center_xy)
      : rest_(SkeletonPose::Rest(skeleton)) {
    const size_t num_segments = skeleton.segments.size();
    std::vector<std::vector<Eigen::Quaterniond>> keys(num_segments);
    for (int k = first; k <= last; ++k) {
      const std::vector<Eigen::Quaterniond> local =
          ConvertFrame(bvh, k, skeleton, joint_of, correction);
      for (size_t s = 0; s < num_segments; ++s) keys[s].push_back(local[s]);
      root_.push_back(scale * (WorldFromBvh() * bvh.translations[k][joint_of[0]]));
      times_.push_back(k * bvh.frame_time_s);
    }
    Eigen::Vector2d mean_xy = Eigen::Vector2d::Zero();
    for (const Eigen::Vector3d& p : root_) mean_xy += p.head<2>();
    mean_xy /= static_cast<double>(root_.size());
    for (Eigen::Vector3d& p : root_) p.head<2>() += center_xy - mean_xy;
    first_keys_.resize(num_segments);
    for (size_t s = 0; s < num_segments; ++s) {
      first_keys_[s] = keys[s].front();
      if (times_.size() >= 2) splines_.emplace_back(times_, keys[s]);
    }
  }

  double start_time() const { return times_.front(); }

  // The pose at file time tau (seconds), clamped to the converted frames.
  SkeletonPose At(double tau) const {
    SkeletonPose pose = rest_;
    if (splines_.empty()) {
      pose.rotations = first_keys_;
      pose.root_translation = root_.front();
      return pose;
    }
    tau = std::clamp(tau, times_.front(), times_.back());
    for (size_t s = 0; s < splines_.size(); ++s)
      pose.rotations[s] = splines_[s].Evaluate(tau).normalized();
    const double dt = times_[1] - times_[0];
    const size_t i = std::min(times_.size() - 2, static_cast<size_t>((tau - times_.front()) / dt));
    const double u = std::clamp((tau - times_[i]) / (times_[i + 1] - times_[i]), 0.0, 1.0);
    pose.root_translation = (1.0 - u) * root_[i] + u * root_[i + 1];
    return pose;
  }

 private:
  SkeletonPose rest_;
  std::vector<double> times_;
  std::vector<SquadSpline> splines_;
  std::vector<Eigen::Quaterniond> first_keys_;
  std::vector<Eigen::Vector3d> root_;
};

}  // namespace

std::string BvhMotionOptions::Check() const {
  if (!(tpose_s >= 0.0)) return "tpose_s must not be negative";
  if (!(blend_s > 0.0)) return "blend_s must be positive";
  if (!(start_s >= 0.0)) return "start_s must not be negative";
  if (!(unit_m >= 0.0)) return "unit_m must not be negative (0: automatic)";
  if (!volume_center_xy.allFinite()) return "volume_center_xy must be finite";
  return "";
}

std::vector<SkeletonPose> MotionFromBvh(const BvhMotion& bvh, const std::string& file_name,
                                        const Humanoid& humanoid, const BvhMotionOptions& options,
                                        double rate_hz, int num_frames) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "BvhMotionOptions: " + problem);
  CheckArgument(rate_hz > 0.0 && num_frames >= 0,
                "MotionFromBvh: need rate_hz > 0, num_frames >= 0");
  CheckInput(bvh.num_frames() >= 1 && bvh.frame_time_s > 0.0 && !bvh.joints.empty(), file_name,
             "MOTION", "the file has no frames (or no frame time)");
  const Skeleton& skeleton = humanoid.skeleton;
  const std::vector<int> joint_of = MapJoints(bvh, skeleton);
  CheckInput(joint_of[0] >= 0, file_name, "HIERARCHY",
             "no root joint named Hips (the joints are mapped onto the humanoid by name)");
  const std::vector<Eigen::Quaterniond> correction = RestCorrections(bvh, skeleton, joint_of);

  // Scale from the file's units: given, or the humanoid's hip height over the file's.
  const SkeletonPose rest_pose = SkeletonPose::Rest(skeleton);
  const double rest_sole = SoleHeight(humanoid, rest_pose);
  double scale = options.unit_m;
  if (!(scale > 0.0)) {
    const std::vector<Eigen::Vector3d> rest = BvhRestPositions(bvh);
    double lowest = rest[0].y();
    for (const Eigen::Vector3d& p : rest) lowest = std::min(lowest, p.y());
    const double bvh_height = rest[joint_of[0]].y() - lowest;
    CheckInput(bvh_height > 0.0, file_name, "HIERARCHY", "the root is not above the other joints");
    scale = (rest_pose.root_translation.z() - rest_sole) / bvh_height;
  }

  // The file's frames that the take uses.
  const double motion_s = std::max(0.0, num_frames / rate_hz - options.tpose_s - options.blend_s);
  const int first = std::min(bvh.num_frames() - 1,
                             static_cast<int>(std::floor(options.start_s / bvh.frame_time_s)));
  const int last =
      std::min(bvh.num_frames() - 1,
               static_cast<int>(std::ceil((options.start_s + motion_s) / bvh.frame_time_s)) + 1);
  const ConvertedMotion motion(bvh, skeleton, joint_of, correction, scale, first, last,
                               options.volume_center_xy);

  const SkeletonPose start = motion.At(motion.start_time());
  std::vector<SkeletonPose> poses;
  poses.reserve(num_frames);
  for (int frame = 0; frame < num_frames; ++frame) {
    const double t = frame / rate_hz;
    SkeletonPose pose = rest_pose;
    pose.root_translation = Eigen::Vector3d(start.root_translation.x(), start.root_translation.y(),
                                            rest_pose.root_translation.z());
    const double w = Smoothstep((t - options.tpose_s) / options.blend_s);
    if (w > 0.0) {
      const double tau = motion.start_time() + std::max(0.0, t - options.tpose_s - options.blend_s);
      const SkeletonPose target = w < 1.0 ? start : motion.At(tau);
      for (size_t s = 0; s < pose.rotations.size(); ++s)
        pose.rotations[s] = Slerp(Eigen::Quaterniond::Identity(), target.rotations[s], w);
      pose.root_translation.head<2>() = target.root_translation.head<2>();
      if (options.floor_contact)
        pose.root_translation.z() -= SoleHeight(humanoid, pose) - rest_sole;
      else
        pose.root_translation.z() = target.root_translation.z();
    }
    poses.push_back(pose);
  }
  EnforceHemisphereContinuity(&poses);
  return poses;
}

std::vector<SkeletonPose> MotionFromBvhFile(const std::filesystem::path& path,
                                            const Humanoid& humanoid,
                                            const BvhMotionOptions& options, double rate_hz,
                                            int num_frames) {
  return MotionFromBvh(ReadBvh(path), path.string(), humanoid, options, rate_hz, num_frames);
}

}  // namespace hamilton
