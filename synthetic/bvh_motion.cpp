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

// Softened minimum height of the sole points (as in the procedural walk).
double SoleHeight(const Humanoid& humanoid, const SkeletonPose& pose) {
  const std::vector<Rigid3d> world_from_segment = ForwardKinematics(humanoid.skeleton, pose);
  constexpr double kTau = 0.002;
  std::vector<double> z;
  double min_z = 1e9;
  for (const auto& [segment, point] : humanoid.contact_points) {
    z.push_back((world_from_segment[segment] * point).z());
    min_z = std::min(min_z, z.back());
  }
  double sum = 0.0;
  for (double zi : z) sum += std::exp(-(zi - min_z) / kTau);
  return min_z - kTau * std::log(sum);
}

}  // namespace

std::string BvhMotionOptions::Check() const {
  if (!(tpose_s >= 0.0)) return "tpose_s must not be negative";
  if (!(blend_s > 0.0)) return "blend_s must be positive";
  if (!(start_s >= 0.0)) return "start_s must not be negative";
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
  const int num_segments = static_cast<int>(skeleton.segments.size());
  const int num_joints = static_cast<int>(bvh.joints.size());

  // Segment -> BVH joint.
  std::map<std::string, int> joint_index;
  for (int j = 0; j < num_joints; ++j)
    if (!bvh.joints[j].end_site) joint_index.emplace(bvh.joints[j].name, j);
  std::vector<int> joint_of(num_segments, -1);
  std::vector<bool> used(num_joints, false);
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
  CheckInput(joint_of[0] >= 0, file_name, "HIERARCHY",
             "no root joint named Hips (the joints are mapped onto the humanoid by name)");

  // Rest positions of the BVH joints (all channels zero), in the file's axes and units.
  std::vector<Eigen::Vector3d> rest(num_joints);
  for (int j = 0; j < num_joints; ++j)
    rest[j] = (bvh.joints[j].parent >= 0 ? rest[bvh.joints[j].parent] : Eigen::Vector3d::Zero()) +
              bvh.joints[j].offset;
  const Eigen::Matrix3d A = WorldFromBvh();
  const Eigen::Quaterniond qA(A);

  // Rest corrections C_s: our rest bone direction onto the BVH rest bone direction (world axes).
  const SkeletonPose rest_pose = SkeletonPose::Rest(skeleton);
  const std::vector<Rigid3d> rest_frames = ForwardKinematics(skeleton, rest_pose);
  std::vector<std::vector<int>> children(num_segments);
  for (int s = 1; s < num_segments; ++s) children[skeleton.segments[s].parent].push_back(s);
  auto main_child = [&](int s) -> int {
    // The child along the body's main chain: the one whose name does not start a side branch of
    // the thorax (clavicles) or the pelvis (thighs), i.e. the spine or the limb's next segment.
    for (int c : children[s]) {
      const std::string& name = skeleton.segments[c].name;
      if (name.find("clavicle") == 0 || name.find("thigh") == 0) continue;
      return c;
    }
    return -1;
  };
  std::vector<Eigen::Quaterniond> correction(num_segments, Eigen::Quaterniond::Identity());
  for (int s = 1; s < num_segments; ++s) {
    const int b = joint_of[s];
    if (b < 0) continue;
    Eigen::Vector3d ours = Eigen::Vector3d::Zero(), theirs = Eigen::Vector3d::Zero();
    for (int c = main_child(s); c >= 0; c = main_child(c)) {
      if (joint_of[c] < 0) continue;
      ours = rest_frames[c].translation - rest_frames[s].translation;
      theirs = A * (rest[joint_of[c]] - rest[b]);
      if (theirs.norm() > 1e-9 && ours.norm() > 1e-9) break;
    }
    if (theirs.norm() <= 1e-9) {
      // A leaf (head, hand, toes): the furthest descendant of the BVH joint, and a fixed direction
      // of ours (up for the head, along the arm for the hand, forward for the toes).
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

  // Scale from the file's units: the humanoid's hip height over the file's.
  double lowest = rest[0].y();
  for (const Eigen::Vector3d& p : rest) lowest = std::min(lowest, p.y());
  const double rest_sole = SoleHeight(humanoid, rest_pose);
  const double our_height = rest_pose.root_translation.z() - rest_sole;
  const double bvh_height = rest[joint_of[0]].y() - lowest;
  CheckInput(bvh_height > 0.0, file_name, "HIERARCHY", "the root is not above the other joints");
  const double scale = our_height / bvh_height;

  // The file's frames that the take uses, converted to local rotations of the humanoid.
  const double motion_s = std::max(0.0, num_frames / rate_hz - options.tpose_s - options.blend_s);
  const int first = std::min(bvh.num_frames() - 1,
                             static_cast<int>(std::floor(options.start_s / bvh.frame_time_s)));
  const int last =
      std::min(bvh.num_frames() - 1,
               static_cast<int>(std::ceil((options.start_s + motion_s) / bvh.frame_time_s)) + 1);
  std::vector<double> key_times;
  std::vector<std::vector<Eigen::Quaterniond>> keys(num_segments);
  std::vector<Eigen::Vector3d> root_keys;
  for (int k = first; k <= last; ++k) {
    std::vector<Eigen::Quaterniond> world(num_joints);
    for (int j = 0; j < num_joints; ++j)
      world[j] = (bvh.joints[j].parent >= 0 ? world[bvh.joints[j].parent]
                                            : Eigen::Quaterniond::Identity()) *
                 bvh.rotations[k][j];
    std::vector<Eigen::Quaterniond> ours(num_segments);
    for (int s = 0; s < num_segments; ++s) {
      const int parent = skeleton.segments[s].parent;
      if (joint_of[s] >= 0)
        ours[s] = (qA * world[joint_of[s]] * qA.conjugate() * correction[s]).normalized();
      else
        ours[s] = parent >= 0 ? ours[parent] : Eigen::Quaterniond::Identity();
      keys[s].push_back(parent >= 0 ? (ours[parent].conjugate() * ours[s]).normalized() : ours[s]);
    }
    root_keys.push_back(scale * (A * bvh.translations[k][joint_of[0]]));
    key_times.push_back(k * bvh.frame_time_s);
  }
  Eigen::Vector2d mean_xy = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3d& p : root_keys) mean_xy += p.head<2>();
  mean_xy /= static_cast<double>(root_keys.size());
  for (Eigen::Vector3d& p : root_keys) p.head<2>() += options.volume_center_xy - mean_xy;
  std::vector<SquadSpline> splines;
  if (key_times.size() >= 2)
    for (int s = 0; s < num_segments; ++s) splines.emplace_back(key_times, keys[s]);

  auto file_pose = [&](double tau) {
    SkeletonPose pose = rest_pose;
    tau = std::clamp(tau, key_times.front(), key_times.back());
    if (splines.empty()) {
      for (int s = 0; s < num_segments; ++s) pose.rotations[s] = keys[s].front();
      pose.root_translation = root_keys.front();
      return pose;
    }
    for (int s = 0; s < num_segments; ++s)
      pose.rotations[s] = splines[s].Evaluate(tau).normalized();
    const size_t i = std::min(key_times.size() - 2,
                              static_cast<size_t>((tau - key_times.front()) / bvh.frame_time_s));
    const double u = std::clamp((tau - key_times[i]) / (key_times[i + 1] - key_times[i]), 0.0, 1.0);
    pose.root_translation = (1.0 - u) * root_keys[i] + u * root_keys[i + 1];
    return pose;
  };

  const SkeletonPose start = file_pose(key_times.front());
  std::vector<SkeletonPose> poses;
  poses.reserve(num_frames);
  for (int frame = 0; frame < num_frames; ++frame) {
    const double t = frame / rate_hz;
    SkeletonPose pose = rest_pose;
    pose.root_translation = Eigen::Vector3d(start.root_translation.x(), start.root_translation.y(),
                                            rest_pose.root_translation.z());
    const double w = Smoothstep((t - options.tpose_s) / options.blend_s);
    if (w > 0.0) {
      const double tau = key_times.front() + std::max(0.0, t - options.tpose_s - options.blend_s);
      const SkeletonPose target = w < 1.0 ? start : file_pose(tau);
      for (int s = 0; s < num_segments; ++s)
        pose.rotations[s] = Slerp(Eigen::Quaterniond::Identity(), target.rotations[s], w);
      pose.root_translation.head<2>() = target.root_translation.head<2>();
      pose.root_translation.z() -= SoleHeight(humanoid, pose) - rest_sole;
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
