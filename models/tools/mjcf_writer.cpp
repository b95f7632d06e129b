// ZTK chain -> MJCF text. Deterministic: the same chain always gives the same bytes.
#include "models/tools/mjcf_writer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <sstream>
#include <utility>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "models/tools/chain_text.hpp"

namespace pedilab::ztk {

namespace {

struct Pose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

struct WorldBox {
  Eigen::Matrix3d axes;
  Eigen::Vector3d centre;
  Eigen::Vector3d half_extents;
};

// Separating-axis test of two oriented boxes (15 axes); touching counts as overlapping.
bool overlap(const WorldBox& a, const WorldBox& b) {
  const Eigen::Matrix3d r = a.axes.transpose() * b.axes;
  const Eigen::Matrix3d abs_r = r.cwiseAbs().array() + 1e-12;
  const Eigen::Vector3d t = a.axes.transpose() * (b.centre - a.centre);
  const Eigen::Vector3d& ea = a.half_extents;
  const Eigen::Vector3d& eb = b.half_extents;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(t(i)) > ea(i) + eb.dot(abs_r.row(i))) return false;
  }
  for (int j = 0; j < 3; ++j) {
    if (std::abs(t.dot(r.col(j))) > ea.dot(abs_r.col(j)) + eb(j)) return false;
  }
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = ea(i1) * abs_r(i2, j) + ea(i2) * abs_r(i1, j);
      const double rb = eb(j1) * abs_r(i, j2) + eb(j2) * abs_r(i, j1);
      if (std::abs(t(i2) * r(i1, j) - t(i1) * r(i2, j)) > ra + rb) return false;
    }
  }
  return true;
}

class Writer {
 public:
  Writer(const Chain& chain, const MjcfOptions& options)
      : chain_(chain), options_(options), root_(root_link(chain)), order_(depth_first_order(chain)) {}

  std::string run() {
    header();
    out_ << fmt::format("<mujoco model=\"{}\">\n", options_.model_name);
    out_ << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
    out_ << fmt::format("  <option gravity=\"0 0 {}\"/>\n", num(-options_.gravity));
    out_ << "  <worldbody>\n";
    out_ << "    <geom name=\"floor\" type=\"plane\" size=\"5 5 0.1\"/>\n";
    body(root_, 2);
    out_ << "  </worldbody>\n";
    actuators();
    exclusions();
    out_ << "</mujoco>\n";
    return out_.str();
  }

 private:
  void header() {
    out_ << generated_header(
        "pedilab-ztk2mjcf", options_.source_name,
        "  Every revolute link is a hinge about its frame's z axis; masses, inertias (about the COM),\n"
        "  COM offsets, frames and limits are the file's. Collision geometry: the bounding box of each\n"
        "  shape in its link frame. Actuators: torque motors limited to the rated torque.\n",
        options_.licence_text);
  }

  void body(std::size_t index, int depth) {
    const Link& link = chain_.links[index];
    const std::string pad(static_cast<std::size_t>(2 * depth), ' ');
    std::string placement;
    if (link.joint == JointType::Float) {
      placement = fmt::format(" pos=\"{}\"", vec(chain_.initial.position));
      const double angle = chain_.initial.angle_axis.norm();
      if (angle > 0.0) {
        const Eigen::Quaterniond q(Eigen::AngleAxisd(angle, chain_.initial.angle_axis / angle));
        placement += fmt::format(" quat=\"{} {} {} {}\"", num(q.w()), num(q.x()), num(q.y()), num(q.z()));
      }
    } else {
      placement = fmt::format(" pos=\"{}\"", vec(link.translation));
      if (link.rotation != Eigen::Matrix3d::Identity()) {
        placement += fmt::format(" xyaxes=\"{} {}\"", vec(link.rotation.col(0)), vec(link.rotation.col(1)));
      }
    }
    out_ << fmt::format("{}<body name=\"{}\"{}>\n", pad, link.name, placement);
    if (link.joint == JointType::Float) {
      out_ << fmt::format("{}  <freejoint name=\"root\"/>\n", pad);
    } else if (link.joint == JointType::Revolute) {
      std::string range;
      if (link.min_deg && link.max_deg) {
        constexpr double rad = std::numbers::pi / 180.0;
        range = fmt::format(" limited=\"true\" range=\"{} {}\"", num(*link.min_deg * rad), num(*link.max_deg * rad));
      }
      out_ << fmt::format("{}  <joint name=\"{}\" type=\"hinge\" axis=\"0 0 1\"{}/>\n", pad, link.name, range);
    }
    if (link.mass > 0.0) {
      const Eigen::Matrix3d& i = link.inertia;
      out_ << fmt::format("{}  <inertial pos=\"{}\" mass=\"{}\" fullinertia=\"{} {} {} {} {} {}\"/>\n", pad,
                          vec(link.com), num(link.mass), num(i(0, 0)), num(i(1, 1)), num(i(2, 2)), num(i(0, 1)),
                          num(i(0, 2)), num(i(1, 2)));
    }
    for (const std::string& shape_name : link.shapes) {
      const Box box = bounding_box(*chain_.find_shape(shape_name));
      out_ << fmt::format("{}  <geom name=\"{}\" type=\"box\" pos=\"{}\" size=\"{}\"/>\n", pad, shape_name,
                          vec(box.centre), vec(box.half_extents));
    }
    for (std::size_t child : children(chain_, index)) body(child, depth + 1);
    out_ << fmt::format("{}</body>\n", pad);
  }

  void actuators() {
    out_ << "  <actuator>\n";
    const std::string limit = num(options_.rated_torque);
    for (std::size_t i : order_) {
      const Link& link = chain_.links[i];
      if (link.joint != JointType::Revolute) continue;
      out_ << fmt::format("    <motor name=\"{0}\" joint=\"{0}\" gear=\"1\" ctrllimited=\"true\" ctrlrange=\"-{1} {1}\"/>\n",
                          link.name, limit);
    }
    out_ << "  </actuator>\n";
  }

  // World pose of every link with all joints at zero and the root at its initial pose.
  std::vector<Pose> initial_poses() const {
    std::vector<Pose> poses(chain_.links.size());
    for (std::size_t i : order_) {
      const Link& link = chain_.links[i];
      if (link.joint == JointType::Float) {
        const double angle = chain_.initial.angle_axis.norm();
        if (angle > 0.0) poses[i].rotation = Eigen::AngleAxisd(angle, chain_.initial.angle_axis / angle).toRotationMatrix();
        poses[i].position = chain_.initial.position;
      } else {
        const Pose& parent = poses[index_of(link.parent)];
        poses[i].rotation = parent.rotation * link.rotation;
        poses[i].position = parent.position + parent.rotation * link.translation;
      }
    }
    return poses;
  }

  std::size_t index_of(const std::string& name) const {
    for (std::size_t i = 0; i < chain_.links.size(); ++i) {
      if (chain_.links[i].name == name) return i;
    }
    return chain_.links.size();
  }

  bool boxes_overlap(std::size_t a, std::size_t b, const std::vector<Pose>& poses) const {
    for (const std::string& sa : chain_.links[a].shapes) {
      for (const std::string& sb : chain_.links[b].shapes) {
        const Box ba = bounding_box(*chain_.find_shape(sa));
        const Box bb = bounding_box(*chain_.find_shape(sb));
        const WorldBox wa{poses[a].rotation, poses[a].position + poses[a].rotation * ba.centre, ba.half_extents};
        const WorldBox wb{poses[b].rotation, poses[b].position + poses[b].rotation * bb.centre, bb.half_extents};
        if (overlap(wa, wb)) return true;
      }
    }
    return false;
  }

  void exclusions() {
    // Pairs in body order (position in order_), so the output does not depend on the file order.
    std::vector<std::size_t> rank(chain_.links.size());
    for (std::size_t k = 0; k < order_.size(); ++k) rank[order_[k]] = k;
    std::set<std::pair<std::size_t, std::size_t>> pairs;
    const auto add = [&](std::size_t a, std::size_t b) {
      const Link& la = chain_.links[a];
      const Link& lb = chain_.links[b];
      if (la.parent == lb.name || lb.parent == la.name) return;  // MuJoCo excludes these itself
      pairs.insert(std::minmax(rank[a], rank[b]));
    };
    for (std::size_t i : order_) {
      if (chain_.links[i].shapes.empty()) continue;
      for (std::size_t a = index_of(chain_.links[i].parent); a < chain_.links.size();
           a = index_of(chain_.links[a].parent)) {
        if (!chain_.links[a].shapes.empty()) {
          add(i, a);
          break;
        }
      }
    }
    const std::vector<Pose> poses = initial_poses();
    for (std::size_t a = 0; a < chain_.links.size(); ++a) {
      for (std::size_t b = a + 1; b < chain_.links.size(); ++b) {
        if (boxes_overlap(a, b, poses)) add(a, b);
      }
    }
    if (pairs.empty()) return;
    out_ << "  <contact>\n";
    for (const auto& [a, b] : pairs) {
      out_ << fmt::format("    <exclude body1=\"{}\" body2=\"{}\"/>\n", chain_.links[order_[a]].name,
                          chain_.links[order_[b]].name);
    }
    out_ << "  </contact>\n";
  }

  const Chain& chain_;
  const MjcfOptions& options_;
  std::size_t root_ = 0;
  std::vector<std::size_t> order_;  // depth-first, children in file order: MuJoCo's body order
  std::ostringstream out_;
};

}  // namespace

std::string write_mjcf(const Chain& chain, const MjcfOptions& options) {
  check_rated_torque(options.rated_torque);
  return Writer(chain, options).run();
}

}  // namespace pedilab::ztk
