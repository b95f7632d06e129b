// URDF -> MJCF text -> mjModel. urdfdom checks the URDF (links, joints, limits); its tree loses the
// file's order, so TinyXML (which urdfdom parses with) gives the order of the <joint> elements:
// children are written in that order, which is MuJoCo's body and joint order (the ZTK converter
// writes the URDF in the MJCF's order, so both files give the same indices).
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
#include <vector>

#include <Eigen/Geometry>
#include <console_bridge/console.h>
#include <fmt/format.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include "core/robot/robot_sensors.hpp"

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

class MjcfWriter {
 public:
  MjcfWriter(const RobotSettings& settings, const urdf::ModelInterface& urdf, std::map<std::string, int> joint_order)
      : settings_(settings), urdf_(urdf), joint_order_(std::move(joint_order)), file_(settings.model.filename().string()) {}

  std::string run() {
    check_named_links();
    out_ << fmt::format("<mujoco model=\"{}\">\n", xml_escaped(urdf_.getName()));
    out_ << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
    out_ << "  <option gravity=\"0 0 -9.80665\"/>\n";  // standard gravity: a URDF gives none
    out_ << "  <worldbody>\n";
    out_ << "    <geom name=\"floor\" type=\"plane\" size=\"5 5 0.1\"/>\n";
    body(*urdf_.getRoot(), 2);
    out_ << "  </worldbody>\n";
    out_ << "  <actuator>\n" << motors_.str() << "  </actuator>\n";
    out_ << "</mujoco>\n";
    return out_.str();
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

  void body(const urdf::Link& link, int depth) {
    const std::string pad(static_cast<std::size_t>(2 * depth), ' ');
    const std::string name = xml_escaped(link.name);
    if (!link.parent_joint) {
      out_ << fmt::format("{}<body name=\"{}\" pos=\"0 0 {}\">\n", pad, name, exact(standing_height()));
      out_ << fmt::format("{}  <freejoint name=\"root\"/>\n", pad);
    } else {
      out_ << fmt::format("{}<body name=\"{}\"{}>\n", pad, name, placement(link.parent_joint->parent_to_joint_origin_transform));
      joint(*link.parent_joint, pad + "  ");
    }
    inertial(link, pad + "  ");
    if (const FootSettings* foot = foot_of(link.name)) {
      sole(link, *foot, pad + "  ");
    } else {
      for (const auto& collision : link.collision_array) geom(link, *collision, pad + "  ");
    }
    for (const auto& child : children(link)) body(*child, depth + 1);
    out_ << fmt::format("{}</body>\n", pad);
  }

  void joint(const urdf::Joint& joint, const std::string& pad) {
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
    out_ << fmt::format("{}<joint name=\"{}\" type=\"{}\" axis=\"{}\"{}/>\n", pad, name, type,
                        exact(vector_of(joint.axis)), range);
    double torque = settings_.rated_torque;  // a continuous joint may leave its limit out
    if (joint.limits) {
      if (!(joint.limits->effort > 0.0) || !std::isfinite(joint.limits->effort)) {
        fail(fmt::format("joint '{}': <limit effort> must be a positive torque, got {}", joint.name, joint.limits->effort));
      }
      torque = joint.limits->effort;
    }
    motors_ << fmt::format("    <motor name=\"{0}\" joint=\"{0}\" gear=\"1\" ctrllimited=\"true\" ctrlrange=\"-{1} {1}\"/>\n",
                           name, exact(torque));
  }

  // The inertia tensor rotated from the <inertial> frame into the link frame: MuJoCo's fullinertia
  // is in the body frame.
  void inertial(const urdf::Link& link, const std::string& pad) {
    if (!link.inertial || !(link.inertial->mass > 0.0)) return;  // a massless link is a frame
    const urdf::Inertial& in = *link.inertial;
    Eigen::Matrix3d frame_inertia;
    frame_inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Matrix3d r = rotation_of(in.origin.rotation).normalized().toRotationMatrix();
    const Eigen::Matrix3d i = r * frame_inertia * r.transpose();
    out_ << fmt::format("{}<inertial pos=\"{}\" mass=\"{}\" fullinertia=\"{} {} {} {} {} {}\"/>\n", pad,
                        exact(vector_of(in.origin.position)), exact(in.mass), exact(i(0, 0)), exact(i(1, 1)),
                        exact(i(2, 2)), exact(i(0, 1)), exact(i(0, 2)), exact(i(1, 2)));
  }

  std::string geom_name(const std::string& name) {
    if (name.empty() || !geom_names_.insert(name).second) return "";  // MuJoCo names must be unique
    return fmt::format(" name=\"{}\"", xml_escaped(name));
  }

  void geom(const urdf::Link& link, const urdf::Collision& collision, const std::string& pad) {
    const std::string head = fmt::format("{}<geom{}", pad, geom_name(collision.name));
    const std::string where = placement(collision.origin);
    const urdf::Geometry& g = *collision.geometry;
    switch (g.type) {
      case urdf::Geometry::BOX:
        out_ << fmt::format("{} type=\"box\"{} size=\"{}\"/>\n", head, where,
                            exact(vector_of(static_cast<const urdf::Box&>(g).dim) / 2.0));
        break;
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(g);
        out_ << fmt::format("{} type=\"cylinder\"{} size=\"{} {}\"/>\n", head, where, exact(c.radius), exact(c.length / 2.0));
        break;
      }
      case urdf::Geometry::SPHERE:
        out_ << fmt::format("{} type=\"sphere\"{} size=\"{}\"/>\n", head, where,
                            exact(static_cast<const urdf::Sphere&>(g).radius));
        break;
      default:
        fail(fmt::format("link '{}': <collision> meshes are not supported (boxes, cylinders, spheres)", link.name));
    }
  }

  // The sole box robot.yaml describes replaces the foot link's own collision geometry.
  void sole(const urdf::Link& link, const FootSettings& foot, const std::string& pad) {
    const SoleGeometry size = foot.sole.geometry();
    const Eigen::Vector3d half(size.length / 2.0, size.width / 2.0, kSoleThickness / 2.0);
    const Eigen::Vector3d centre = foot.sole.centre() + Eigen::Vector3d(0.0, 0.0, half.z());
    out_ << fmt::format("{}<geom{} type=\"box\" pos=\"{}\" size=\"{}\"/>\n", pad, geom_name(link.name + "_sole"),
                        exact(centre), exact(half));
  }

  const RobotSettings& settings_;
  const urdf::ModelInterface& urdf_;
  std::map<std::string, int> joint_order_;
  std::string file_;
  std::set<std::string> geom_names_;
  std::ostringstream out_;
  std::ostringstream motors_;
};

}  // namespace

bool is_urdf(const std::filesystem::path& model) { return model.extension() == ".urdf"; }

std::string mjcf_from_urdf(const RobotSettings& settings) {
  const std::string file = settings.model.string();
  std::ifstream in(settings.model, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw ConfigError(fmt::format("{}: cannot read '{}'", settings.where("model"), file));

  TiXmlDocument xml;
  xml.Parse(text.str().c_str());
  if (xml.Error()) throw ConfigError(fmt::format("{}:{}: malformed XML: {}", file, xml.ErrorRow(), xml.ErrorDesc()));
  const TiXmlElement* robot = xml.FirstChildElement("robot");
  if (!robot) throw ConfigError(fmt::format("{}: no <robot> element", file));
  std::map<std::string, int> joint_order;
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    if (const char* name = j->Attribute("name")) joint_order.emplace(name, static_cast<int>(joint_order.size()));
  }

  std::string errors;
  const urdf::ModelInterfaceSharedPtr model = parse_with_urdfdom(text.str(), errors);
  if (!model) throw ConfigError(fmt::format("{}: {}", file, errors));
  return MjcfWriter(settings, *model, std::move(joint_order)).run();
}

mjModel* load_urdf_model(const RobotSettings& settings) {
  const std::string mjcf = with_robot_sensors(mjcf_from_urdf(settings), settings);
  // MuJoCo reads the text from its virtual file system: nothing touches the disk.
  const auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(mjcf.size())) != 0) {
    throw ConfigError(fmt::format("{}: MuJoCo's virtual file system refused the converted model", settings.model.string()));
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], mjcf.data(), mjcf.size());
  std::array<char, 1024> error{};
  mjModel* model = mj_loadXML(name, vfs.get(), error.data(), static_cast<int>(error.size()));
  mj_deleteVFS(vfs.get());
  if (!model) {
    throw ConfigError(fmt::format("{}: MuJoCo cannot load the model converted from '{}': {}", settings.where("model"),
                                  settings.model.string(), error.data()));
  }
  return model;
}

}  // namespace pedilab
