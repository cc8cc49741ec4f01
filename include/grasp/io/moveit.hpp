#pragma once
/// @file
/// A plan's grasps as MoveIt grasps: a YAML list of moveit_msgs/Grasp messages
/// (ROS 2 field names), ready for a pick pipeline that reads them (see the README's
/// "Frames" for the frame contract).

#include <string>

namespace grasp {

struct MoveItOptions {
  /// The frame every pose and direction is given in: the object's (header.frame_id).
  std::string frame_id{"object"};
  /// The joint that the two-finger postures set to the jaw opening [m]; rename it to
  /// your gripper's. Hands with more fingers get empty postures.
  std::string opening_joint{"grasp_opening"};
  /// min_distance of the approach and the retreat, as a share of their distance.
  double min_distance_fraction{0.5};
  /// 1 or 2: the layout of durations (ROS 1 {secs, nsecs}, ROS 2 {sec, nanosec}).
  int ros{2};
  /// time_from_start of the postures' one trajectory point [s], >= 0.
  double posture_time{0.5};
};

/// The grasps of a plan document (the JSON `grasp plan` writes), best first:
/// grasp_pose is the flange pose (the end-effector link MoveIt moves is the
/// flange); pre_grasp_approach runs along the approach for pregrasp.distance;
/// post_grasp_retreat along retreat.direction for retreat.distance;
/// post_place_retreat back out along -approach for the same distance; the
/// postures are, for a URDF hand, its actuated joints (mimic joints follow) at the
/// pre-grasp and grasp, with the joint efforts of the planned forces in the grasp
/// posture, and for the fingertip model the two-finger jaw opening (opening_joint)
/// or nothing; grasp_quality is the score; max_contact_force the largest planned
/// finger force [N].
/// @throws InputError naming `source` for a document that is not a plan.
std::string moveit_grasps_yaml(const std::string& plan_json, const std::string& source,
                               const MoveItOptions& options = {});

}  // namespace grasp
