#include "reports/render/render_model.hpp"

#include <array>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace pedilab {

namespace {

// Inserted before <worldbody>: the sky, the floor's texture and material.
constexpr std::string_view kAssets = R"(
  <asset>
    <texture name="pedilab_sky" type="skybox" builtin="gradient" rgb1="1 1 1" rgb2="0.86 0.89 0.93" width="64" height="64"/>
    <texture name="pedilab_checker" type="2d" builtin="checker" rgb1="0.93 0.93 0.92" rgb2="0.84 0.85 0.86"
             mark="edge" markrgb="0.62 0.64 0.68" width="256" height="256"/>
    <material name="pedilab_floor" texture="pedilab_checker" texrepeat="10 10" texuniform="true" reflectance="0"/>
  </asset>
)";
// Inserted at the start of <worldbody>.
constexpr std::string_view kLight = R"(
    <light name="pedilab_sun" directional="true" castshadow="true" pos="0 0 4" dir="0.35 0.45 -1"
           diffuse="0.55 0.55 0.55" specular="0.15 0.15 0.15"/>
)";

struct NamedColour {
  std::string_view suffix;
  std::array<float, 4> rgba;
};
constexpr std::array<NamedColour, 3> kNamedColours{{
    {"_blue", {0.16F, 0.36F, 0.72F, 1.0F}},
    {"_white", {0.90F, 0.90F, 0.88F, 1.0F}},
    {"_black", {0.18F, 0.18F, 0.20F, 1.0F}},
}};
constexpr std::array<float, 4> kUnnamedColour{0.62F, 0.64F, 0.68F, 1.0F};  // the frames' aluminium

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read the MJCF for rendering", path.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The MJCF text with the renderer's sky, floor material and light; `source` names it in messages.
std::string render_copy_text(std::string text, const std::filesystem::path& source) {
  const std::size_t worldbody = text.find("<worldbody>");
  if (worldbody == std::string::npos) {
    throw std::runtime_error(fmt::format("{}: no <worldbody> to render", source.string()));
  }
  text.insert(worldbody + std::string_view("<worldbody>").size(), kLight);
  text.insert(worldbody, kAssets);
  return text;
}

struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

void colour_geoms(mjModel* m) {
  const int floor_material = mj_name2id(m, mjOBJ_MATERIAL, "pedilab_floor");
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] == mjGEOM_PLANE && m->geom_bodyid[g] == 0) {
      m->geom_matid[g] = floor_material;
      for (int c = 0; c < 4; ++c) m->geom_rgba[4 * g + c] = 1.0F;
      continue;
    }
    if (m->geom_matid[g] >= 0) continue;  // the model's own material
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    std::array<float, 4> rgba = kUnnamedColour;
    for (const NamedColour& c : kNamedColours) {
      if (name != nullptr && ends_with(name, c.suffix)) rgba = c.rgba;
    }
    std::memcpy(m->geom_rgba + 4 * g, rgba.data(), sizeof(rgba));
  }
}

// A URDF robot's render copy: converted again with its <visual> geometry (urdf_model.hpp), the
// same package path and meshes.
MjModelPtr load_urdf_render_copy(const RobotModel& robot) {
  UrdfConversionOptions options = *robot.urdf_conversion();
  options.visuals = true;
  const std::filesystem::path& urdf = robot.settings().model;
  try {
    return MjModelPtr(load_urdf_model(robot.settings(), options, nullptr,
                                      [&](const std::string& text) { return render_copy_text(text, urdf); }));
  } catch (const ConfigError& e) {
    throw std::runtime_error(fmt::format("the render copy does not load: {}", e.what()));
  }
}

MjModelPtr load_mjcf_render_copy(const std::filesystem::path& mjcf) {
  const std::string text = render_copy_text(read_text(mjcf), mjcf);
  // The copy lives in a virtual file beside the original, so relative asset paths still resolve.
  const std::string name = "pedilab-render-copy.xml";
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(text.size())) != 0) {
    throw std::runtime_error("rendering: cannot make MuJoCo's virtual file of the render copy");
  }
  const int file = mj_findFileVFS(vfs.get(), name.c_str());
  std::memcpy(vfs->filedata[file], text.data(), text.size());
  std::array<char, 1000> error{};
  const std::string path = (mjcf.parent_path() / name).string();
  MjModelPtr m(mj_loadXML(path.c_str(), vfs.get(), error.data(), static_cast<int>(error.size())));
  if (!m) throw std::runtime_error(fmt::format("{}: the render copy does not load: {}", mjcf.string(), error.data()));
  return m;
}

}  // namespace

MjModelPtr load_render_model(const RobotModel& robot, int width, int height) {
  const std::filesystem::path& model = robot.settings().model;
  MjModelPtr m = robot.urdf_conversion() ? load_urdf_render_copy(robot) : load_mjcf_render_copy(model);
  if (m->nq != robot.nq() || m->nv != robot.nv()) {
    throw std::runtime_error(fmt::format("{}: the render copy has nq {} (the model {})", model.string(), m->nq, robot.nq()));
  }
  colour_geoms(m.get());
  m->vis.global.offwidth = width;
  m->vis.global.offheight = height;
  m->vis.headlight.ambient[0] = m->vis.headlight.ambient[1] = m->vis.headlight.ambient[2] = 0.35F;
  m->vis.headlight.diffuse[0] = m->vis.headlight.diffuse[1] = m->vis.headlight.diffuse[2] = 0.45F;
  m->vis.headlight.specular[0] = m->vis.headlight.specular[1] = m->vis.headlight.specular[2] = 0.1F;
  m->vis.quality.shadowsize = 2048;
  m->vis.quality.offsamples = 4;  // multisampled edges
  return m;
}

}  // namespace pedilab
