// ZTK chain -> URDF text. Deterministic: the same chain always gives the same bytes.
#include "models/tools/urdf_writer.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "models/tools/chain_text.hpp"

namespace pedilab::ztk {

namespace {

// Shortest text that reads back as exactly `v`.
std::string exact(double v) {
  if (v == 0.0) v = 0.0;  // no "-0"
  return fmt::format("{}", v);
}

// The frame as MuJoCo makes it from the MJCF's xyaxes (x normalised, y made orthogonal to it),
// as URDF roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Vector3d roll_pitch_yaw(const Eigen::Matrix3d& axes) {
  const Eigen::Vector3d x = axes.col(0).normalized();
  const Eigen::Vector3d y = (axes.col(1) - x.dot(axes.col(1)) * x).normalized();
  Eigen::Matrix3d r;
  r << x, y, x.cross(y);
  const double cos_pitch = std::hypot(r(0, 0), r(1, 0));
  const double pitch = std::atan2(-r(2, 0), cos_pitch);
  // Below this, yaw and roll are one angle (gimbal lock): yaw 0, the roll carries it.
  constexpr double kGimbalLock = 1e-12;
  if (cos_pitch < kGimbalLock) {
    const double sin_pitch = pitch > 0.0 ? 1.0 : -1.0;
    return {std::atan2(sin_pitch * r(0, 1), r(1, 1)), pitch, 0.0};
  }
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

class Writer {
 public:
  Writer(const Chain& chain, const UrdfOptions& options) : chain_(chain), options_(options) {}

  std::string run() {
    out_ << "<?xml version=\"1.0\"?>\n";
    out_ << generated_header(
        "pedilab-ztk2mjcf --urdf", options_.source_name,
        "  Every revolute link is a revolute joint about its frame's z axis; masses, inertias (about the\n"
        "  COM, in the link frame), COM offsets, frames and limits are the file's. Collision geometry: the\n"
        "  bounding box of each shape in its link frame. Effort limits: the rated torque. Velocity limits\n"
        "  are not in the source model (0: unknown). The floating root is the URDF's root link.\n",
        options_.licence_text);
    out_ << fmt::format("<robot name=\"{}\">\n", options_.model_name);
    for (std::size_t i : depth_first_order(chain_)) {
      if (chain_.links[i].joint != JointType::Float) joint(chain_.links[i]);
      link(chain_.links[i]);
    }
    out_ << "</robot>\n";
    return out_.str();
  }

 private:
  void link(const Link& link) {
    out_ << fmt::format("  <link name=\"{}\">\n", link.name);
    if (link.mass > 0.0) {
      const Eigen::Matrix3d& i = link.inertia;
      out_ << "    <inertial>\n"
           << fmt::format("      <origin xyz=\"{}\" rpy=\"0 0 0\"/>\n", vec(link.com))
           << fmt::format("      <mass value=\"{}\"/>\n", num(link.mass))
           << fmt::format("      <inertia ixx=\"{}\" ixy=\"{}\" ixz=\"{}\" iyy=\"{}\" iyz=\"{}\" izz=\"{}\"/>\n",
                          num(i(0, 0)), num(i(0, 1)), num(i(0, 2)), num(i(1, 1)), num(i(1, 2)), num(i(2, 2)))
           << "    </inertial>\n";
    }
    for (const std::string& shape_name : link.shapes) {
      const Box box = bounding_box(*chain_.find_shape(shape_name));
      const Eigen::Vector3d& h = box.half_extents;
      out_ << fmt::format("    <collision name=\"{}\">\n", shape_name)
           << fmt::format("      <origin xyz=\"{}\" rpy=\"0 0 0\"/>\n", vec(box.centre))
           << fmt::format("      <geometry><box size=\"{} {} {}\"/></geometry>\n", exact(2.0 * as_written(h(0))),
                          exact(2.0 * as_written(h(1))), exact(2.0 * as_written(h(2))))
           << "    </collision>\n";
    }
    out_ << "  </link>\n";
  }

  void joint(const Link& link) {
    const bool revolute = link.joint == JointType::Revolute;
    const bool limited = link.min_deg && link.max_deg;
    const char* type = !revolute ? "fixed" : limited ? "revolute" : "continuous";
    const Eigen::Vector3d rpy = roll_pitch_yaw(link.rotation);
    out_ << fmt::format("  <joint name=\"{}\" type=\"{}\">\n", link.name, type)
         << fmt::format("    <parent link=\"{}\"/>\n    <child link=\"{}\"/>\n", link.parent, link.name)
         << fmt::format("    <origin xyz=\"{}\" rpy=\"{} {} {}\"/>\n", vec(link.translation), exact(rpy(0)),
                        exact(rpy(1)), exact(rpy(2)));
    if (revolute) {
      out_ << "    <axis xyz=\"0 0 1\"/>\n";
      constexpr double rad = std::numbers::pi / 180.0;
      const std::string range =
          limited ? fmt::format(" lower=\"{}\" upper=\"{}\"", num(*link.min_deg * rad), num(*link.max_deg * rad)) : "";
      out_ << fmt::format("    <limit{} effort=\"{}\" velocity=\"0\"/>\n", range, num(options_.rated_torque));
    }
    out_ << "  </joint>\n";
  }

  const Chain& chain_;
  const UrdfOptions& options_;
  std::ostringstream out_;
};

}  // namespace

std::string write_urdf(const Chain& chain, const UrdfOptions& options) {
  check_rated_torque(options.rated_torque);
  return Writer(chain, options).run();
}

}  // namespace pedilab::ztk
