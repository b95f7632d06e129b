#pragma once
// The layout of the paper's Fig. 7, shared by the whole-body check and the drive: the planned ZMP
// against another ZMP (by inverse dynamics, or measured), x and y against t, the support region's
// extent shaded. The data go inline as the gnuplot datablock $zmp.

#include <string>

#include <Eigen/Core>

#include "core/geometry/support_region.hpp"

namespace pedilab {

// A number for a gnuplot datablock; NaN (e.g. an undefined ZMP) as gnuplot's NaN: a gap.
std::string gnuplot_value(double v);

// The datablock's first lines; `other` names the compared ZMP in its column comment.
std::string zmp_figure_begin(const std::string& other);
// One row: t, the planned ZMP, the other ZMP and the support region's extent along x and y.
std::string zmp_figure_row(double t, const Eigen::Vector2d& planned, const Eigen::Vector2d& other,
                           const SupportRegion& support);
// The two panels, after the datablock's "EOD"; the labels name the shaded region and the other ZMP.
std::string zmp_figure_panels(const std::string& title, const std::string& support_label,
                              const std::string& other_label);

}  // namespace pedilab
