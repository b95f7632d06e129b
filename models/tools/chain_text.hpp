#pragma once
// What the ZTK writers (MJCF, URDF) share: number formatting, the box of a shape, the body order
// and the generated-file header.

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "models/tools/ztk_model.hpp"

namespace pedilab::ztk {

// 12 significant digits: the file gives at most 9, derived values (radians) need no more.
std::string num(double v);
std::string vec(const Eigen::Vector3d& v);
// The value num(v) stands for, as a reader of the MJCF parses it.
double as_written(double v);

struct Box {
  Eigen::Vector3d centre;  // in the link frame
  Eigen::Vector3d half_extents;
};

// The box bounding a shape's vertices in its link frame (a sole polyhedron is exactly its box).
Box bounding_box(const Shape& shape);

// The floating root's index in chain.links (the first link if none floats).
std::size_t root_link(const Chain& chain);
// Children of a link, in file order.
std::vector<std::size_t> children(const Chain& chain, std::size_t link);
// Depth first from the root, children in file order: MuJoCo's body order.
std::vector<std::size_t> depth_first_order(const Chain& chain);

// Throws ZtkError unless the rated torque is a positive number.
void check_rated_torque(double rated_torque);

// The XML comment opening a generated file: `tool` made it from `source`, `description` says what
// the file holds (lines of text), then the source's licence.
std::string generated_header(const std::string& tool, const std::string& source, const std::string& description,
                             const std::string& licence_text);

}  // namespace pedilab::ztk
