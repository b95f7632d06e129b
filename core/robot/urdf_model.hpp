#pragma once
// The URDF route of robot.yaml's `model:`: urdfdom reads the URDF, this writes the MJCF pedilab
// needs from it (a free joint on the trunk, a level floor, robot.yaml's sole boxes, one torque motor
// per joint, the collision geometry with its meshes) and MuJoCo compiles that text and the mesh
// files from its virtual file system: nothing is written to disk.
//
// Meshes (package_path.hpp says how their names resolve; mesh_file.hpp what MuJoCo 2.2 reads): a
// <collision> mesh that resolves to a file MuJoCo reads becomes a mesh geom (MuJoCo collides its
// convex hull; contacts between a parent and a child body are filtered by MuJoCo's default,
// others are not), its `scale` honoured; any other is dropped, said in one note per link. The
// feet's geometry is always replaced by robot.yaml's soles. <visual> geometry is written only for
// the renderer (UrdfConversionOptions::visuals); inertias are the URDF's <inertial>s, never the
// geoms' (inertiafromgeom="false"). <transmission>, <gazebo> and <material> do not change the
// model (a visual's material colour is drawn). A xacro file is refused: run xacro first.

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "core/config/robot_settings.hpp"

namespace pedilab {

// A robot.yaml `model:` naming a URDF (by its extension, .urdf), or a xacro file (.xacro, refused).
bool is_urdf(const std::filesystem::path& model);

struct UrdfConversionOptions {
  std::vector<std::filesystem::path> package_path;  // searched before PEDILAB_PACKAGE_PATH
  // The render variant: the links' <visual> geometry as visual-only geoms (contype = conaffinity
  // = 0, group 1) and, on a link with any, its collision geometry in group 3 (not drawn).
  bool visuals = false;
  // Mesh files MuJoCo refused when the model compiled, with its reason: dropped like a missing file.
  std::map<std::filesystem::path, std::string> refused;
};

// A mesh file in MuJoCo's virtual file system: its name there, the file it was read from, the bytes.
struct MeshAsset {
  std::string vfs_name;
  std::filesystem::path file;
  std::string data;
};

struct ConvertedUrdf {
  std::string mjcf;
  std::vector<MeshAsset> meshes;
  std::map<std::string, std::filesystem::path> mesh_files;  // MJCF mesh asset name -> its file
  // One line per link with a dropped collision mesh: "<urdf>: link 'l': collision mesh 'uri'
  // dropped: why; ...".
  std::vector<std::string> notes;
  // The URDF and every mesh file its collision or visual geometry names that resolved.
  std::vector<std::filesystem::path> files;
};

// The MJCF made from the URDF settings.model names. Throws ConfigError naming the URDF and the
// element (malformed XML, a revolute joint without <limit>, a trunk or foot that is no link, a
// xacro file, ...).
ConvertedUrdf convert_urdf(const RobotSettings& settings, const UrdfConversionOptions& options = {});
std::string mjcf_from_urdf(const RobotSettings& settings);  // convert_urdf(settings).mjcf

// A change of the MJCF text before it is compiled (the renderer's additions).
using MjcfEdit = std::function<std::string(const std::string&)>;

// Compiles convert_urdf(settings, options) (changed by `edit`, if given); the caller owns the
// model. A mesh MuJoCo refuses is added to options.refused and the model converted again without
// it. `conversion` (if given) receives the conversion compiled. Throws ConfigError.
mjModel* load_urdf_model(const RobotSettings& settings, UrdfConversionOptions& options,
                         ConvertedUrdf* conversion = nullptr, const MjcfEdit& edit = {});
mjModel* load_urdf_model(const RobotSettings& settings);

// Compiles an MJCF text with its meshes from MuJoCo's virtual file system; nullptr with `error`
// (MuJoCo's message) when it does not compile.
mjModel* compile_mjcf_text(const std::string& mjcf, const std::vector<MeshAsset>& meshes, std::string& error);

}  // namespace pedilab
