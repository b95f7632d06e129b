// URDF -> MJCF text -> mjModel. urdfdom checks the URDF (links, joints, limits); its tree loses the
// file's order, so TinyXML (which urdfdom parses with) gives the order of the <joint> elements:
// children are written in that order, which is MuJoCo's body and joint order (the ZTK converter
// writes the URDF in the MJCF's order, so both files give the same indices). Mesh file names are
// resolved here (package_path.hpp), their files read into MuJoCo's virtual file system under names
// of pedilab's (MuJoCo 2.2's VFS keeps file names without their folders, so two meshes called
// base.stl in two folders would collide), and MuJoCo compiles them with the text.
#include "core/robot/urdf_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <console_bridge/console.h>
#include <fmt/format.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include "core/robot/mesh_file.hpp"
#include "core/robot/package_path.hpp"

namespace pedilab {

namespace {

// Only the bottom face of a sole box touches a level floor; its thickness matters to nothing else.
constexpr double kSoleThickness = 0.005;  // [m]

// Shortest text that reads back as exactly `v`, so the MJCF carries the URDF's doubles unchanged.
std::string exact(double v) {
  if (v == 0.0) v = 0.0;  // no "-0"
  return fmt::format("{}", v);
}

std::string exact(const Eigen::Vector3d& v) { return exact(v.x()) + " " + exact(v.y()) + " " + exact(v.z()); }

std::string xml_escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

Eigen::Vector3d vector_of(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }
Eigen::Quaterniond rotation_of(const urdf::Rotation& r) { return Eigen::Quaterniond(r.w, r.x, r.y, r.z); }

// " pos=... quat=..." of a URDF pose (quat left out when it is the identity).
std::string placement(const urdf::Pose& pose) {
  std::string out = fmt::format(" pos=\"{}\"", exact(vector_of(pose.position)));
  const urdf::Rotation& r = pose.rotation;
  if (r.x != 0.0 || r.y != 0.0 || r.z != 0.0) {
    out += fmt::format(" quat=\"{} {} {} {}\"", exact(r.w), exact(r.x), exact(r.y), exact(r.z));
  }
  return out;
}

// urdfdom reports through console_bridge: collect its errors for the message instead of printing.
class ErrorCollector : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) messages_.push_back(text);
  }
  std::string joined() const { return messages_.empty() ? "not a valid URDF" : fmt::format("{}", fmt::join(messages_, "; ")); }

 private:
  std::vector<std::string> messages_;
};

urdf::ModelInterfaceSharedPtr parse_with_urdfdom(const std::string& text, std::string& errors) {
  static std::mutex console_bridge_mutex;  // the output handler is process-wide
  const std::lock_guard lock(console_bridge_mutex);
  ErrorCollector collector;
  console_bridge::useOutputHandler(&collector);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& e) {  // e.g. a malformed version attribute
    collector.log(e.what(), console_bridge::CONSOLE_BRIDGE_LOG_ERROR, nullptr, 0);
  }
  console_bridge::restorePreviousOutputHandler();
  errors = collector.joined();
  return model;
}

// The name of the converted model in MuJoCo's virtual file system.
constexpr const char* kModelFile = "pedilab-urdf-model.xml";

// Render groups (MuJoCo draws 0, 1 and 2 by default): a link's visual geometry in 1, its collision
// geometry in 3 when it has visual geometry, so only one of the two is drawn.
constexpr const char* kVisualGeom = " contype=\"0\" conaffinity=\"0\" group=\"1\"";
constexpr const char* kHiddenGeom = " group=\"3\"";

class MjcfWriter {
 public:
  MjcfWriter(const RobotSettings& settings, const urdf::ModelInterface& urdf, std::map<std::string, int> joint_order,
             const UrdfConversionOptions& options)
      : settings_(settings),
        urdf_(urdf),
        joint_order_(std::move(joint_order)),
        options_(options),
        file_(settings.model.filename().string()),
        base_(std::filesystem::absolute(settings.model).parent_path()),
        search_(package_search_path(options.package_path)) {}

  ConvertedUrdf run() {
    check_named_links();
    record(std::filesystem::absolute(settings_.model).lexically_normal());
    std::ostringstream world;
    body(world, *urdf_.getRoot(), 2);
    out_ << fmt::format("<mujoco model=\"{}\">\n", xml_escaped(urdf_.getName()));
    out_ << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
    out_ << "  <option gravity=\"0 0 -9.80665\"/>\n";  // standard gravity: a URDF gives none
    if (!assets_.str().empty()) out_ << "  <asset>\n" << assets_.str() << "  </asset>\n";
    out_ << "  <worldbody>\n";
    out_ << "    <geom name=\"floor\" type=\"plane\" size=\"5 5 0.1\"/>\n";
    out_ << world.str();
    out_ << "  </worldbody>\n";
    out_ << exclusions();
    out_ << "  <actuator>\n" << motors_.str() << "  </actuator>\n";
    out_ << "</mujoco>\n";
    converted_.mjcf = out_.str();
    return std::move(converted_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw ConfigError(fmt::format("{}: {}", settings_.model.string(), what)); }

  void check_named_links() const {
    const auto link_named = [&](const std::string& name, const std::string& key) {
      if (!urdf_.getLink(name)) throw ConfigError(fmt::format("{}: no link '{}' in {}", settings_.where(key), name, file_));
    };
    link_named(settings_.trunk, "trunk");
    link_named(settings_.left.body, "feet.left.body");
    link_named(settings_.right.body, "feet.right.body");
    if (urdf_.getRoot()->name != settings_.trunk) {
      throw ConfigError(fmt::format("{}: link '{}' is not the root link of {} ('{}'): the trunk floats",
                                    settings_.where("trunk"), settings_.trunk, file_, urdf_.getRoot()->name));
    }
  }

  const FootSettings* foot_of(const std::string& link) const {
    if (link == settings_.left.body) return &settings_.left;
    if (link == settings_.right.body) return &settings_.right;
    return nullptr;
  }

  // Children in the order of their joints in the file.
  std::vector<urdf::LinkConstSharedPtr> children(const urdf::Link& link) const {
    std::vector<urdf::LinkConstSharedPtr> out(link.child_links.begin(), link.child_links.end());
    std::sort(out.begin(), out.end(), [&](const auto& a, const auto& b) {
      return joint_order_.at(a->parent_joint->name) < joint_order_.at(b->parent_joint->name);
    });
    return out;
  }

  // Link frames in the world with every joint at zero and the root at the origin.
  Eigen::Isometry3d zero_pose(const urdf::Link& link) const {
    if (!link.parent_joint) return Eigen::Isometry3d::Identity();
    const urdf::Pose& p = link.parent_joint->parent_to_joint_origin_transform;
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    local.linear() = rotation_of(p.rotation).normalized().toRotationMatrix();
    local.translation() = vector_of(p.position);
    return zero_pose(*urdf_.getLink(link.parent_joint->parent_link_name)) * local;
  }

  // The root's height that puts the lower sole on the floor with every joint at zero.
  double standing_height() const {
    double lowest = INFINITY;
    for (const FootSettings* foot : {&settings_.left, &settings_.right}) {
      lowest = std::min(lowest, (zero_pose(*urdf_.getLink(foot->body)) * foot->sole.centre()).z());
    }
    return -lowest;
  }

  void body(std::ostringstream& out, const urdf::Link& link, int depth) {
    const std::string pad(static_cast<std::size_t>(2 * depth), ' ');
    const std::string name = xml_escaped(link.name);
    if (!link.parent_joint) {
      out << fmt::format("{}<body name=\"{}\" pos=\"0 0 {}\">\n", pad, name, exact(standing_height()));
      out << fmt::format("{}  <freejoint name=\"root\"/>\n", pad);
    } else {
      out << fmt::format("{}<body name=\"{}\"{}>\n", pad, name, placement(link.parent_joint->parent_to_joint_origin_transform));
      joint(out, *link.parent_joint, pad + "  ");
    }
    inertial(out, link, pad + "  ");
    const std::string visuals = visual_geoms(link, pad + "  ");
    const char* group = visuals.empty() ? "" : kHiddenGeom;
    body_order_.push_back(&link);
    if (const FootSettings* foot = foot_of(link.name)) {
      sole(out, link, *foot, pad + "  ", group);
      colliding_.insert(link.name);
    } else {
      std::vector<std::string> dropped;
      for (const auto& collision : link.collision_array) {
        std::string problem;
        const std::string shape = geometry(link, *collision->geometry, problem);
        if (shape.empty()) {
          const auto& mesh = static_cast<const urdf::Mesh&>(*collision->geometry);
          dropped.push_back(fmt::format("collision mesh '{}' dropped: {}", mesh.filename, problem));
          continue;
        }
        out << fmt::format("{}  <geom{}{}{}{}/>\n", pad, geom_name(collision->name), shape, placement(collision->origin), group);
        colliding_.insert(link.name);
      }
      if (!dropped.empty()) {
        converted_.notes.push_back(fmt::format("{}: link '{}': {}", settings_.model.string(), link.name, fmt::join(dropped, "; ")));
      }
    }
    out << visuals;
    for (const auto& child : children(link)) body(out, *child, depth + 1);
    out << fmt::format("{}</body>\n", pad);
  }

  // Adjacent links do not collide: MuJoCo filters a body and its parent itself, and a link and its
  // nearest ancestor with collision geometry are excluded here (links without geometry, such as
  // the middle link of a two-axis hip, do not separate neighbours), as the ZTK converter does.
  std::string exclusions() const {
    std::string out;
    const auto parent_of = [&](const urdf::Link* link) -> const urdf::Link* {
      return link->parent_joint ? urdf_.getLink(link->parent_joint->parent_link_name).get() : nullptr;
    };
    for (const urdf::Link* link : body_order_) {
      if (!colliding_.count(link->name)) continue;
      const urdf::Link* parent = parent_of(link);
      const urdf::Link* ancestor = parent;
      while (ancestor && !colliding_.count(ancestor->name)) ancestor = parent_of(ancestor);
      if (!ancestor || ancestor == parent) continue;
      out += fmt::format("    <exclude body1=\"{}\" body2=\"{}\"/>\n", xml_escaped(ancestor->name), xml_escaped(link->name));
    }
    return out.empty() ? "" : "  <contact>\n" + out + "  </contact>\n";
  }

  void joint(std::ostringstream& out, const urdf::Joint& joint, const std::string& pad) {
    const std::string name = xml_escaped(joint.name);
    const char* type = nullptr;
    switch (joint.type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS: type = "hinge"; break;
      case urdf::Joint::PRISMATIC: type = "slide"; break;
      case urdf::Joint::FIXED: return;
      default: fail(fmt::format("joint '{}': only revolute, continuous, prismatic and fixed joints are supported below "
                                "the root link", joint.name));
    }
    std::string range;
    if (joint.type != urdf::Joint::CONTINUOUS && joint.limits) {
      range = fmt::format(" limited=\"true\" range=\"{} {}\"", exact(joint.limits->lower), exact(joint.limits->upper));
    }
    out << fmt::format("{}<joint name=\"{}\" type=\"{}\" axis=\"{}\"{}/>\n", pad, name, type,
                       exact(vector_of(joint.axis)), range);
    std::string limit;  // a continuous joint may leave its limit out: robot.yaml's rated_torque then
    if (joint.limits) {
      if (!(joint.limits->effort > 0.0) || !std::isfinite(joint.limits->effort)) {
        fail(fmt::format("joint '{}': <limit effort> must be a positive torque, got {}", joint.name, joint.limits->effort));
      }
      limit = fmt::format(" ctrllimited=\"true\" ctrlrange=\"-{0} {0}\"", exact(joint.limits->effort));
    }
    motors_ << fmt::format("    <motor name=\"{0}\" joint=\"{0}\" gear=\"1\"{1}/>\n", name, limit);
  }

  // The inertia tensor rotated from the <inertial> frame into the link frame: MuJoCo's fullinertia
  // is in the body frame.
  void inertial(std::ostringstream& out, const urdf::Link& link, const std::string& pad) {
    if (!link.inertial || !(link.inertial->mass > 0.0)) return;  // a massless link is a frame
    const urdf::Inertial& in = *link.inertial;
    Eigen::Matrix3d frame_inertia;
    frame_inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Matrix3d r = rotation_of(in.origin.rotation).normalized().toRotationMatrix();
    const Eigen::Matrix3d i = r * frame_inertia * r.transpose();
    out << fmt::format("{}<inertial pos=\"{}\" mass=\"{}\" fullinertia=\"{} {} {} {} {} {}\"/>\n", pad,
                       exact(vector_of(in.origin.position)), exact(in.mass), exact(i(0, 0)), exact(i(1, 1)),
                       exact(i(2, 2)), exact(i(0, 1)), exact(i(0, 2)), exact(i(1, 2)));
  }

  std::string geom_name(const std::string& name) {
    if (name.empty() || !geom_names_.insert(name).second) return "";  // MuJoCo names must be unique
    return fmt::format(" name=\"{}\"", xml_escaped(name));
  }

  // A geom's type and size attributes, or "" with `problem` for a mesh that is not given to MuJoCo.
  std::string geometry(const urdf::Link& link, const urdf::Geometry& g, std::string& problem) {
    switch (g.type) {
      case urdf::Geometry::BOX:
        return fmt::format(" type=\"box\" size=\"{}\"", exact(vector_of(static_cast<const urdf::Box&>(g).dim) / 2.0));
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(g);
        return fmt::format(" type=\"cylinder\" size=\"{} {}\"", exact(c.radius), exact(c.length / 2.0));
      }
      case urdf::Geometry::SPHERE:
        return fmt::format(" type=\"sphere\" size=\"{}\"", exact(static_cast<const urdf::Sphere&>(g).radius));
      case urdf::Geometry::MESH: {
        const std::string asset = mesh_asset(static_cast<const urdf::Mesh&>(g), problem);
        return asset.empty() ? "" : fmt::format(" type=\"mesh\" mesh=\"{}\"", asset);
      }
    }
    fail(fmt::format("link '{}': unknown geometry type {}", link.name, static_cast<int>(g.type)));
  }

  // The MJCF mesh asset of a URDF <mesh> (one per file and scale), or "" with `problem`.
  std::string mesh_asset(const urdf::Mesh& mesh, std::string& problem) {
    problem = mesh_format_problem(mesh.filename);  // a .dae is of no use wherever it is
    if (!problem.empty()) return "";
    const ResolvedFile resolved = resolve_model_file(mesh.filename, base_, search_);
    problem = resolved.problem;
    if (problem.empty()) {
      if (const auto refused = options_.refused.find(resolved.file); refused != options_.refused.end()) problem = refused->second;
    }
    if (!problem.empty()) return "";
    const std::string scale = exact(vector_of(mesh.scale));
    const std::string key = resolved.file.string() + "\n" + scale;
    if (const auto known = mesh_assets_.find(key); known != mesh_assets_.end()) return known->second;
    const std::string* vfs_name = read_into_vfs(resolved.file, problem);
    if (!vfs_name) return "";
    const std::string name = fmt::format("mesh{}", mesh_assets_.size());
    assets_ << fmt::format("    <mesh name=\"{}\" file=\"{}\"{}/>\n", name, *vfs_name,
                           scale == "1 1 1" ? "" : fmt::format(" scale=\"{}\"", scale));
    mesh_assets_.emplace(key, name);
    converted_.mesh_files.emplace(name, resolved.file);
    return name;
  }

  // The file's name in MuJoCo's virtual file system, read on first use; nullptr with `problem`.
  const std::string* read_into_vfs(const std::filesystem::path& file, std::string& problem) {
    if (const auto known = vfs_names_.find(file); known != vfs_names_.end()) {
      problem = known->second.second;
      return problem.empty() ? &known->second.first : nullptr;
    }
    record(file);
    MeshBytes bytes = read_mesh_file(file);
    problem = bytes.problem;
    std::string vfs_name;
    if (problem.empty()) {
      vfs_name = fmt::format("pedilab_mesh{}{}", converted_.meshes.size(), bytes.extension);
      converted_.meshes.push_back({vfs_name, file, std::move(bytes.data)});
    }
    const auto& entry = vfs_names_.emplace(file, std::pair{vfs_name, problem}).first->second;
    return problem.empty() ? &entry.first : nullptr;
  }

  // The link's <visual> geometry for the renderer (UrdfConversionOptions::visuals), "" if none is
  // drawn. Without `visuals`, only the files its meshes resolve to are recorded.
  std::string visual_geoms(const urdf::Link& link, const std::string& pad) {
    std::string out;
    for (const auto& visual : link.visual_array) {
      if (!visual->geometry) continue;
      if (!options_.visuals) {
        if (visual->geometry->type != urdf::Geometry::MESH) continue;
        const std::string& uri = static_cast<const urdf::Mesh&>(*visual->geometry).filename;
        const ResolvedFile resolved = resolve_model_file(uri, base_, search_);
        if (resolved.problem.empty() && mesh_format_problem(uri).empty()) record(resolved.file);
        continue;
      }
      std::string problem;
      const std::string shape = geometry(link, *visual->geometry, problem);
      if (shape.empty()) continue;  // not drawn: a mesh that does not resolve
      out += fmt::format("{}<geom{}{}{}{}{}/>\n", pad, geom_name(visual->name), shape, placement(visual->origin),
                         kVisualGeom, material(*visual));
    }
    return out;
  }

  // ` material="..."` for a visual's colour (a texture alone is not drawn), "" without one.
  std::string material(const urdf::Visual& visual) {
    if (!visual.material) return "";
    const urdf::Color& c = visual.material->color;
    if (!visual.material->texture_filename.empty() && c.r == 0.0F && c.g == 0.0F && c.b == 0.0F) return "";
    const std::string rgba = fmt::format("{} {} {} {}", exact(c.r), exact(c.g), exact(c.b), exact(c.a));
    auto [it, added] = materials_.emplace(rgba, fmt::format("urdf_material{}", materials_.size()));
    if (added) assets_ << fmt::format("    <material name=\"{}\" rgba=\"{}\"/>\n", it->second, rgba);
    return fmt::format(" material=\"{}\"", it->second);
  }

  void record(const std::filesystem::path& file) {
    if (std::find(converted_.files.begin(), converted_.files.end(), file) == converted_.files.end()) {
      converted_.files.push_back(file);
    }
  }

  // The sole box robot.yaml describes replaces the foot link's own collision geometry.
  void sole(std::ostringstream& out, const urdf::Link& link, const FootSettings& foot, const std::string& pad,
            const char* group) {
    const SoleGeometry size = foot.sole.geometry();
    const Eigen::Vector3d half(size.length / 2.0, size.width / 2.0, kSoleThickness / 2.0);
    const Eigen::Vector3d centre = foot.sole.centre() + Eigen::Vector3d(0.0, 0.0, half.z());
    out << fmt::format("{}<geom{} type=\"box\" pos=\"{}\" size=\"{}\"{}/>\n", pad, geom_name(link.name + "_sole"),
                       exact(centre), exact(half), group);
  }

  const RobotSettings& settings_;
  const urdf::ModelInterface& urdf_;
  std::map<std::string, int> joint_order_;
  const UrdfConversionOptions& options_;
  std::string file_;
  std::filesystem::path base_;                 // the URDF's folder: relative mesh names start here
  std::vector<std::filesystem::path> search_;  // the package path
  std::set<std::string> geom_names_;
  std::vector<const urdf::Link*> body_order_;  // the links as written: MuJoCo's body order
  std::set<std::string> colliding_;            // the links with collision geometry
  std::map<std::string, std::string> mesh_assets_;  // file and scale -> MJCF mesh asset
  std::map<std::filesystem::path, std::pair<std::string, std::string>> vfs_names_;  // file -> VFS name, problem
  std::map<std::string, std::string> materials_;  // rgba -> MJCF material
  ConvertedUrdf converted_;
  std::ostringstream out_;
  std::ostringstream assets_;
  std::ostringstream motors_;
};

// Whether a URDF's XML uses xacro (a xmlns:xacro declaration, or any xacro:* element).
bool uses_xacro(const TiXmlElement& element) {
  if (std::string_view(element.Value()).starts_with("xacro:")) return true;
  for (const TiXmlAttribute* a = element.FirstAttribute(); a; a = a->Next()) {
    if (std::string_view(a->Name()).starts_with("xmlns:xacro")) return true;
  }
  for (const TiXmlElement* child = element.FirstChildElement(); child; child = child->NextSiblingElement()) {
    if (uses_xacro(*child)) return true;
  }
  return false;
}

[[noreturn]] void refuse_xacro(const RobotSettings& settings, const std::string& why) {
  const std::string file = settings.model.string();
  std::filesystem::path urdf =
      settings.model.extension() == ".xacro" ? settings.model.parent_path() / settings.model.stem() : settings.model;
  urdf.replace_extension(settings.model.extension() == ".xacro" ? ".urdf" : ".expanded.urdf");
  throw ConfigError(fmt::format("{}: {} {}: run xacro first (xacro {} > {}) and name the URDF it writes",
                                settings.where("model"), file, why, file, urdf.string()));
}

// "Object name = NAME, ..." of a MuJoCo compiler error: the object it is about.
std::string object_named(const std::string& error) {
  constexpr std::string_view kObject = "Object name = ";
  const std::size_t at = error.find(kObject);
  if (at == std::string::npos) return "";
  const std::size_t start = at + kObject.size();
  return error.substr(start, error.find(',', start) - start);
}

// The first line of a MuJoCo error without its "Error: ", with VFS names replaced by the files.
std::string reason_of(std::string error, const ConvertedUrdf& converted) {
  error = error.substr(0, error.find('\n'));
  if (error.starts_with("Error: ")) error.erase(0, 7);
  for (const MeshAsset& mesh : converted.meshes) {
    for (std::size_t at = 0; (at = error.find(mesh.vfs_name, at)) != std::string::npos; at += mesh.file.string().size()) {
      error.replace(at, mesh.vfs_name.size(), mesh.file.string());
    }
  }
  return "MuJoCo refused it: " + error;
}

}  // namespace

bool is_urdf(const std::filesystem::path& model) { return model.extension() == ".urdf" || model.extension() == ".xacro"; }

ConvertedUrdf convert_urdf(const RobotSettings& settings, const UrdfConversionOptions& options) {
  const std::string file = settings.model.string();
  if (settings.model.extension() == ".xacro") refuse_xacro(settings, "is a xacro file");
  std::ifstream in(settings.model, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw ConfigError(fmt::format("{}: cannot read '{}'", settings.where("model"), file));

  TiXmlDocument xml;
  xml.Parse(text.str().c_str());
  if (xml.Error()) throw ConfigError(fmt::format("{}:{}: malformed XML: {}", file, xml.ErrorRow(), xml.ErrorDesc()));
  const TiXmlElement* robot = xml.FirstChildElement("robot");
  if (!robot) throw ConfigError(fmt::format("{}: no <robot> element", file));
  if (uses_xacro(*robot)) refuse_xacro(settings, "uses xacro (xacro:* elements or the xmlns:xacro namespace)");
  std::map<std::string, int> joint_order;
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    if (const char* name = j->Attribute("name")) joint_order.emplace(name, static_cast<int>(joint_order.size()));
  }

  std::string errors;
  const urdf::ModelInterfaceSharedPtr model = parse_with_urdfdom(text.str(), errors);
  if (!model) throw ConfigError(fmt::format("{}: {}", file, errors));
  return MjcfWriter(settings, *model, std::move(joint_order), options).run();
}

std::string mjcf_from_urdf(const RobotSettings& settings) { return convert_urdf(settings).mjcf; }

mjModel* compile_mjcf_text(const std::string& mjcf, const std::vector<MeshAsset>& meshes, std::string& error) {
  // MuJoCo reads the text and the meshes from its virtual file system: nothing touches the disk.
  const auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const auto add = [&](const std::string& name, const std::string& data) {
    if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(data.size())) != 0) return false;
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name.c_str())], data.data(), data.size());
    return true;
  };
  bool added = add(kModelFile, mjcf);
  for (const MeshAsset& mesh : meshes) added = added && add(mesh.vfs_name, mesh.data);
  if (!added) {
    mj_deleteVFS(vfs.get());
    error = fmt::format("MuJoCo's virtual file system holds at most {} files (the model and {} meshes)", mjMAXVFS,
                        meshes.size());
    return nullptr;
  }
  std::array<char, 1024> message{};
  mjModel* model = mj_loadXML(kModelFile, vfs.get(), message.data(), static_cast<int>(message.size()));
  mj_deleteVFS(vfs.get());
  if (!model) error = message.data();
  return model;
}

mjModel* load_urdf_model(const RobotSettings& settings, UrdfConversionOptions& options, ConvertedUrdf* conversion,
                         const MjcfEdit& edit) {
  for (;;) {
    ConvertedUrdf converted = convert_urdf(settings, options);
    std::string error;
    const std::string text = edit ? edit(converted.mjcf) : converted.mjcf;
    if (mjModel* model = compile_mjcf_text(text, converted.meshes, error)) {
      if (conversion) *conversion = std::move(converted);
      return model;
    }
    // A mesh file MuJoCo cannot read (which the checks here let pass) is dropped like a missing one.
    const auto mesh = converted.mesh_files.find(object_named(error));
    if (mesh == converted.mesh_files.end() || options.refused.count(mesh->second)) {
      throw ConfigError(fmt::format("{}: MuJoCo cannot load the model converted from '{}': {}", settings.where("model"),
                                    settings.model.string(), error));
    }
    options.refused.emplace(mesh->second, reason_of(error, converted));
  }
}

mjModel* load_urdf_model(const RobotSettings& settings) {
  UrdfConversionOptions options;
  return load_urdf_model(settings, options);
}

}  // namespace pedilab
