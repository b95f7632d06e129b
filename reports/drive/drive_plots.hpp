#pragma once
// Figures of a drive: the measured ZMP (centre of pressure of the floor contacts) against the
// planned ZMP and the planned support region, x and y against t (cf. the paper's Fig. 7), and the
// measured COM against the planned COM. Pushes are shaded, a fall is marked. Data are written into
// the scripts, so the figures stand alone.

#include <filesystem>
#include <span>
#include <string>

#include "core/driver/drive_result.hpp"
#include "core/driver/drive_settings.hpp"
#include "core/geometry/support_region.hpp"

namespace pedilab {

// <folder>/drive_zmp.png. Throws PlotError.
void plot_drive_zmp(const std::filesystem::path& folder, const DriveResult& result, std::span<const Push> pushes,
                    const SoleGeometry& sole, const std::string& title);

// <folder>/drive_com.png: x, y and z of the COM. Throws PlotError.
void plot_drive_com(const std::filesystem::path& folder, const DriveResult& result, std::span<const Push> pushes,
                    const std::string& title);

}  // namespace pedilab
