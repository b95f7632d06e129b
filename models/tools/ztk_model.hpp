#pragma once
// The parts of a RoKi ZTK kinematic chain that a MuJoCo model needs, and the parser that reads them.

#include <istream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace pedilab::ztk {

// Bad input: the message is "file:line: key: reason".
class ZtkError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class JointType { Float, Revolute, Fixed };

// A [zeo::shape] polyhedron; a mirrored shape is resolved to its own (mirrored) vertices.
struct Shape {
  std::string name;
  std::vector<Eigen::Vector3d> vertices;  // in the frame of the link that carries it [m]
  int line = 0;
};

// A [roki::link]: the joint turns about the z axis of `rotation`/`translation` (the link frame,
// relative to the parent's); inertia is about the COM, in the link frame.
struct Link {
  std::string name;
  JointType joint = JointType::Fixed;
  std::optional<double> min_deg;
  std::optional<double> max_deg;
  double mass = 0.0;                                       // [kg]; links without mass are frames
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();       // [kg m^2]
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // columns: link axes in the parent frame
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   // link origin in the parent frame [m]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();           // in the link frame [m]
  std::string parent;                                      // empty for the root
  std::vector<std::string> shapes;
  int line = 0;
};

// The [roki::chain::init] pose of the floating root: translation and angle-axis vector.
struct InitialPose {
  std::string link;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d angle_axis = Eigen::Vector3d::Zero();
};

struct Chain {
  std::string name;
  std::vector<Shape> shapes;
  std::vector<Link> links;  // file order
  InitialPose initial;

  const Shape* find_shape(const std::string& name) const;
  const Link* find_link(const std::string& name) const;
};

// Reads a ZTK chain. `file` names the input in messages. Throws ZtkError on bad input. Repairs it
// can make without guessing (a fixed-size block whose closing '}' is missing but whose numbers are
// all there) are reported in `warnings` as "file:line: key: what was repaired".
Chain parse_chain(std::istream& in, const std::string& file, std::vector<std::string>& warnings);

}  // namespace pedilab::ztk
