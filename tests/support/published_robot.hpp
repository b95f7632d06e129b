#pragma once
// The test robot "UT-mu2 as published" (tests/data/published-urdf, make_published_urdf.py): the
// shipped URDF with visual meshes on every link, collision meshes (some resolving, some not) and
// the tags of a ROS description. What it should give, as its generator laid it out.

#include <filesystem>
#include <set>
#include <string>

namespace pedilab::test {

inline std::filesystem::path published_robot_folder() {
  return std::filesystem::path(PEDILAB_SOURCE_DIR) / "tests" / "data" / "published-urdf";
}
inline std::filesystem::path published_robot_yaml() { return published_robot_folder() / "robot.yaml"; }
inline std::filesystem::path published_robot_urdf() { return published_robot_folder() / "ut-mu2-published.urdf"; }
// The folder of its package ut_mu2_description: the --package-path its package:// meshes need.
inline std::filesystem::path published_package_path() { return published_robot_folder() / "packages"; }

// The links whose collision meshes resolve with the package path, and those with meshes that do
// not (a note each; left_hand has two), the feet's meshes aside (the soles replace them).
inline const std::set<std::string>& published_links_with_meshes() {
  static const std::set<std::string> links{"left_hip_abduction", "right_hip_abduction", "left_knee_flexion",
                                           "right_knee_flexion", "left_shoulder_abduction"};
  return links;
}
inline const std::set<std::string>& published_links_with_dropped_meshes() {
  static const std::set<std::string> links{"left_elbow_flexion", "right_elbow_flexion", "right_shoulder_abduction",
                                           "left_hand"};
  return links;
}

}  // namespace pedilab::test
