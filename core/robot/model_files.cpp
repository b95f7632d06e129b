#include "core/robot/model_files.hpp"

#include <algorithm>
#include <array>
#include <string>
#include <string_view>

#include <tinyxml.h>

namespace pedilab {

namespace {

namespace fs = std::filesystem;

enum class AssetFolder { Mesh, Texture };

struct AssetName {
  AssetFolder folder;
  std::string name;
};

class MjcfScan {
 public:
  explicit MjcfScan(const fs::path& mjcf) : main_(fs::absolute(mjcf).lexically_normal()), folder_(main_.parent_path()) {}

  std::vector<fs::path> run() {
    read(main_);
    for (const AssetName& asset : assets_) add(resolved(asset));
    return files_;
  }

 private:
  void add(const fs::path& file) {
    if (std::find(files_.begin(), files_.end(), file) == files_.end()) files_.push_back(file);
  }

  void read(const fs::path& file) {
    add(file);
    TiXmlDocument xml;
    if (!xml.LoadFile(file.string().c_str()) || !xml.RootElement()) return;
    walk(*xml.RootElement());
  }

  void walk(const TiXmlElement& e) {
    const std::string_view tag = e.Value();
    if (tag == "include") {
      if (const char* name = e.Attribute("file")) {
        const fs::path file = against(folder_, name);
        if (std::find(files_.begin(), files_.end(), file) == files_.end()) read(file);
      }
    } else if (tag == "compiler") {
      if (const char* dir = e.Attribute("meshdir")) meshdir_ = dir;
      if (const char* dir = e.Attribute("texturedir")) texturedir_ = dir;
      if (const char* strip = e.Attribute("strippath")) strippath_ = std::string_view(strip) == "true";
    } else if (tag == "mesh" || tag == "skin" || tag == "hfield") {
      if (const char* name = e.Attribute("file"); name && *name) assets_.push_back({AssetFolder::Mesh, name});
    } else if (tag == "texture") {
      constexpr std::array kFiles{"file", "fileright", "fileleft", "fileup", "filedown", "filefront", "fileback"};
      for (const char* attribute : kFiles) {
        if (const char* name = e.Attribute(attribute); name && *name) assets_.push_back({AssetFolder::Texture, name});
      }
    }
    for (const TiXmlElement* child = e.FirstChildElement(); child; child = child->NextSiblingElement()) walk(*child);
  }

  static fs::path against(const fs::path& folder, const fs::path& name) {
    return (name.is_absolute() ? name : folder / name).lexically_normal();
  }

  fs::path resolved(const AssetName& asset) const {
    fs::path name(asset.name);
    if (strippath_) name = name.filename();
    if (name.is_absolute()) return name.lexically_normal();
    return against(against(folder_, asset.folder == AssetFolder::Mesh ? meshdir_ : texturedir_), name);
  }

  fs::path main_;
  fs::path folder_;
  std::string meshdir_;
  std::string texturedir_;
  bool strippath_ = false;
  std::vector<AssetName> assets_;
  std::vector<fs::path> files_;
};

}  // namespace

std::vector<fs::path> mjcf_files(const fs::path& mjcf) { return MjcfScan(mjcf).run(); }

}  // namespace pedilab
