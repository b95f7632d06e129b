// The robot layer's sensors: the model's XML with its includes expanded, the sensor sites and the
// <sensor> block added (TinyXML, which urdfdom already brings), compiled from MuJoCo's virtual file
// system under the model file's own path.
#include "core/robot/robot_sensors.hpp"

#include <array>
#include <cstring>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <tinyxml.h>

namespace pedilab {

namespace {

constexpr const char* kTrunkSite = "pedilab_trunk_imu";
constexpr const char* kGyro = "pedilab_trunk_gyro";
constexpr const char* kAccelerometer = "pedilab_trunk_accelerometer";
constexpr const char* kFloorStep = "pedilab_floor_step";
constexpr std::array<const char*, 2> kAnkleSites{"pedilab_left_ankle", "pedilab_right_ankle"};
constexpr std::array<const char*, 2> kAnkleForces{"pedilab_left_ankle_force", "pedilab_right_ankle_force"};
constexpr std::array<const char*, 2> kAnkleTorques{"pedilab_left_ankle_torque", "pedilab_right_ankle_torque"};

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw std::runtime_error("unreadable");
  return text.str();
}

void parse(TiXmlDocument& doc, const std::string& text, const std::string& file) {
  doc.Parse(text.c_str());
  if (doc.Error()) throw ConfigError(fmt::format("{}:{}: malformed XML: {}", file, doc.ErrorRow(), doc.ErrorDesc()));
  if (!doc.RootElement()) throw ConfigError(fmt::format("{}: no top-level element", file));
}

// MuJoCo's <include>: the included file's top-level element is dropped and its children take the
// include's place; every include's path is relative to the main file's folder; a file at most once.
void expand_includes(TiXmlElement& parent, const std::filesystem::path& folder, const std::string& file,
                     std::set<std::string>& included) {
  TiXmlNode* node = parent.FirstChild();
  while (node) {
    TiXmlElement* element = node->ToElement();
    if (!element || std::strcmp(element->Value(), "include") != 0) {
      if (element) expand_includes(*element, folder, file, included);
      node = node->NextSibling();
      continue;
    }
    const char* name = element->Attribute("file");
    if (!name) throw ConfigError(fmt::format("{}:{}: <include> without a file attribute", file, element->Row()));
    const std::filesystem::path path = folder / name;
    if (!included.insert(path.lexically_normal().string()).second) {
      throw ConfigError(fmt::format("{}:{}: <include file=\"{}\">: included twice (MuJoCo includes a file at most once)",
                                    file, element->Row(), name));
    }
    std::string text;
    try {
      text = read_text(path);
    } catch (const std::runtime_error&) {
      throw ConfigError(fmt::format("{}:{}: <include file=\"{}\">: cannot read '{}'", file, element->Row(), name,
                                    path.string()));
    }
    TiXmlDocument inner;
    parse(inner, text, path.string());
    TiXmlNode* first = nullptr;
    for (const TiXmlNode* child = inner.RootElement()->FirstChild(); child; child = child->NextSibling()) {
      TiXmlNode* copy = parent.InsertBeforeChild(element, *child);
      if (!first) first = copy;
    }
    TiXmlNode* next = first ? first : element->NextSibling();
    parent.RemoveChild(element);
    node = next;  // the inserted children are walked too: nested includes
  }
}

TiXmlElement* find_body(TiXmlElement& element, const std::string& name) {
  for (TiXmlElement* child = element.FirstChildElement(); child; child = child->NextSiblingElement()) {
    if (std::strcmp(child->Value(), "body") == 0) {
      const char* n = child->Attribute("name");
      if (n && name == n) return child;
    }
    if (TiXmlElement* found = find_body(*child, name)) return found;
  }
  return nullptr;
}

TiXmlElement& add(TiXmlNode& parent, const char* tag, std::initializer_list<std::pair<const char*, const char*>> attributes) {
  auto* element = new TiXmlElement(tag);
  for (const auto& [key, value] : attributes) element->SetAttribute(key, value);
  parent.LinkEndChild(element);  // owned by the parent
  return *element;
}

// The name of the top-level default class ("main" unless named), empty if the model declares no
// defaults (MuJoCo 2.2 then knows no class name at all).
std::string top_default_class(const TiXmlElement& root) {
  const TiXmlElement* top = root.FirstChildElement("default");
  if (!top) return "";
  const char* name = top->Attribute("class");
  return name ? name : "main";
}

// Every attribute of the added elements is given; the top default class keeps a body's childclass
// from adding any.
TiXmlElement& add_element(TiXmlNode& parent, const char* tag, const std::string& top_class,
                          std::initializer_list<std::pair<const char*, const char*>> attributes) {
  TiXmlElement& element = add(parent, tag, attributes);
  if (!top_class.empty()) element.SetAttribute("class", top_class.c_str());
  return element;
}

// A massless site at the body's origin, in its frame.
void add_site(TiXmlElement& body, const char* name, const std::string& top_class) {
  add_element(body, "site", top_class, {{"name", name}, {"type", "sphere"}, {"size", "0.005"}, {"pos", "0 0 0"},
                                        {"quat", "1 0 0 0"}, {"group", "5"}, {"rgba", "1 0.4 0 1"}});
}

}  // namespace

std::string with_robot_sensors(const std::string& mjcf, const RobotSettings& settings) {
  const std::string model_file = settings.model.filename().string();
  TiXmlDocument doc;
  parse(doc, mjcf, model_file);
  TiXmlElement& root = *doc.RootElement();
  for (const TiXmlElement* c = root.FirstChildElement("compiler"); c; c = c->NextSiblingElement("compiler")) {
    const char* coordinate = c->Attribute("coordinate");
    if (coordinate && std::strcmp(coordinate, "global") == 0) {
      throw ConfigError(fmt::format("{}:{}: <compiler coordinate=\"global\">: pedilab places its sensor sites in body "
                                    "frames and needs local coordinates",
                                    model_file, c->Row()));
    }
  }
  // The refusal RobotModel gives for a body the compiled model lacks, before MuJoCo compiles.
  const auto body = [&](const std::string& name, const std::string& key) -> TiXmlElement& {
    TiXmlElement* found = find_body(root, name);
    if (!found) throw ConfigError(fmt::format("{}: no body '{}' in {}", settings.where(key), name, model_file));
    return *found;
  };
  const std::string top_class = top_default_class(root);
  add_site(body(settings.trunk, "trunk"), kTrunkSite, top_class);
  add_site(body(settings.left.body, "feet.left.body"), kAnkleSites[0], top_class);
  add_site(body(settings.right.body, "feet.right.body"), kAnkleSites[1], top_class);

  TiXmlElement* world = root.FirstChildElement("worldbody");
  if (!world) throw ConfigError(fmt::format("{}: no <worldbody>", model_file));
  // Placed and enabled only by a floor-step perturbation (MujocoRobot); collides with nothing here.
  add_element(*world, "geom", top_class,
              {{"name", kFloorStep}, {"type", "box"}, {"size", "0.001 0.001 0.001"}, {"pos", "0 0 -1"},
               {"quat", "1 0 0 0"}, {"contype", "0"}, {"conaffinity", "0"}, {"group", "5"}, {"rgba", "0.5 0.5 0.5 0"}});

  TiXmlElement& sensors = add(root, "sensor", {});
  for (std::size_t f = 0; f < 2; ++f) {
    add(sensors, "force", {{"name", kAnkleForces[f]}, {"site", kAnkleSites[f]}});
    add(sensors, "torque", {{"name", kAnkleTorques[f]}, {"site", kAnkleSites[f]}});
  }
  add(sensors, "gyro", {{"name", kGyro}, {"site", kTrunkSite}});
  add(sensors, "accelerometer", {{"name", kAccelerometer}, {"site", kTrunkSite}});

  TiXmlPrinter printer;
  printer.SetIndent("  ");
  doc.Accept(&printer);
  return printer.Str();
}

std::string mjcf_with_robot_sensors(const RobotSettings& settings) {
  const std::string file = settings.model.string();
  std::string text;
  try {
    text = read_text(settings.model);
  } catch (const std::runtime_error&) {
    throw ConfigError(fmt::format("{}: cannot read '{}'", settings.where("model"), file));
  }
  TiXmlDocument doc;
  parse(doc, text, file);
  std::set<std::string> included;
  expand_includes(*doc.RootElement(), settings.model.parent_path(), file, included);
  TiXmlPrinter printer;
  doc.Accept(&printer);
  return with_robot_sensors(printer.Str(), settings);
}

mjModel* compile_mjcf_at(const std::string& mjcf, const std::filesystem::path& path, const RobotSettings& settings) {
  // The virtual file system keeps file names without their folder and looks names up the same
  // way; mj_loadXML takes the folder of the name it is given for includes and assets.
  const std::string name = path.string();
  if (name.size() >= mjMAXVFSNAME) {
    throw ConfigError(fmt::format("{}: the model's path is longer than MuJoCo's {} characters", settings.where("model"),
                                  mjMAXVFSNAME - 1));
  }
  const auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(mjcf.size())) != 0) {
    throw ConfigError(fmt::format("{}: MuJoCo's virtual file system refused the model", settings.where("model")));
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name.c_str())], mjcf.data(), mjcf.size());
  std::array<char, 1024> error{};
  mjModel* model = mj_loadXML(name.c_str(), vfs.get(), error.data(), static_cast<int>(error.size()));
  mj_deleteVFS(vfs.get());
  if (!model) {
    throw ConfigError(fmt::format("{}: MuJoCo cannot load '{}': {}", settings.where("model"), settings.model.string(),
                                  error.data()));
  }
  return model;
}

RobotSensors find_robot_sensors(const mjModel* m, int trunk_body, int left_foot_body, int right_foot_body,
                                const RobotSettings& settings) {
  const std::string file = settings.model.filename().string();
  const auto site = [&](const char* name, int body) {
    const int id = mj_name2id(m, mjOBJ_SITE, name);
    if (id < 0 || m->site_bodyid[id] != body) {
      throw ConfigError(fmt::format("{}: the sensor site '{}' is missing or misplaced", file, name));
    }
    return id;
  };
  const auto sensor = [&](const char* name, int type, int site_id) {
    const int id = mj_name2id(m, mjOBJ_SENSOR, name);
    if (id < 0 || m->sensor_type[id] != type || m->sensor_objid[id] != site_id || m->sensor_dim[id] != 3) {
      throw ConfigError(fmt::format("{}: the sensor '{}' is missing or not the one pedilab adds", file, name));
    }
    return m->sensor_adr[id];
  };
  RobotSensors s;
  const std::array<int, 2> feet{left_foot_body, right_foot_body};
  for (std::size_t f = 0; f < 2; ++f) {
    s.feet[f].site = site(kAnkleSites[f], feet[f]);
    s.feet[f].force = sensor(kAnkleForces[f], mjSENS_FORCE, s.feet[f].site);
    s.feet[f].torque = sensor(kAnkleTorques[f], mjSENS_TORQUE, s.feet[f].site);
  }
  s.imu_site = site(kTrunkSite, trunk_body);
  s.gyro = sensor(kGyro, mjSENS_GYRO, s.imu_site);
  s.accelerometer = sensor(kAccelerometer, mjSENS_ACCELEROMETER, s.imu_site);
  s.floor_step_geom = mj_name2id(m, mjOBJ_GEOM, kFloorStep);
  if (s.floor_step_geom < 0 || m->geom_bodyid[s.floor_step_geom] != 0) {
    throw ConfigError(fmt::format("{}: the floor-step geom '{}' is missing", file, kFloorStep));
  }
  return s;
}

}  // namespace pedilab
