#pragma once
/// @file
/// Reads a kinematic hand: a URDF (liburdfdom, in src/io/urdf_hand.cpp only) and
/// its grasp description, a JSON file next to it (hands/README.md has the fields).
/// Collision meshes are loaded with the project's mesh loader; `package://PKG/PATH`
/// and relative file names are looked up against the URDF's folder, its parent
/// folders, then each folder of $GRASP_PACKAGE_PATH and $ROS_PACKAGE_PATH
/// (colon-separated; PKG/PATH under each).

#include <memory>
#include <string>

#include "grasp/reach/kinematic_hand.hpp"

namespace grasp {

/// Reads the grasp description at `description_path` and the URDF it names
/// ("urdf", relative to the description's folder).
/// @throws FileError for a missing file; InputError naming the file and element
///   for bad content: a URDF that does not parse, a missing link, a joint without
///   limits or effort, a mimic cycle, a mesh that cannot be found, a finger chain
///   that does not connect, a posture outside the limits.
/// `preset`: the files are a shipped hand's, reported as hands/NAME.* in the plan.
std::shared_ptr<const KinematicHand> load_kinematic_hand(const std::string& description_path,
                                                         bool preset = false);

/// The shipped kinematic hands' description files, `hands/NAME.grasp.json` in the
/// hands folder ($GRASP_HANDS_DIR, else the source tree's hands/): "" when NAME is
/// not one.
std::string kinematic_preset_path(const std::string& name);

/// Whether a hand file is a grasp description (it names a "urdf"), not a
/// fingertip-model hand file.
bool is_kinematic_hand_file(const std::string& path);

}  // namespace grasp
