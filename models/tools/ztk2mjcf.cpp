// pedilab-ztk2mjcf: converts a RoKi ZTK robot model into the MuJoCo MJCF model pedilab loads, or
// (--urdf) into a URDF of the same robot.
//   pedilab-ztk2mjcf INPUT.ztk --output OUT.xml --model-name NAME --rated-torque N_M [--licence FILE] [--urdf]
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "models/tools/mjcf_writer.hpp"
#include "models/tools/urdf_writer.hpp"

namespace {

constexpr int kExitBadInput = 2;

int usage(const std::string& problem) {
  std::cerr << "pedilab-ztk2mjcf: " << problem << "\n"
            << "usage: pedilab-ztk2mjcf INPUT.ztk --output OUT.xml --model-name NAME --rated-torque N_M "
               "[--licence FILE] [--urdf]\n";
  return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::string input, output, licence_file;
  pedilab::ztk::MjcfOptions options;
  bool urdf = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string { return i + 1 < argc ? argv[++i] : std::string(); };
    if (arg == "--output") {
      output = value();
    } else if (arg == "--model-name") {
      options.model_name = value();
    } else if (arg == "--urdf") {
      urdf = true;
    } else if (arg == "--licence") {
      licence_file = value();
    } else if (arg == "--rated-torque") {
      const std::string v = value();
      char* end = nullptr;
      options.rated_torque = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0') return usage("--rated-torque: '" + v + "' is not a number");
    } else if (!arg.empty() && arg.front() != '-' && input.empty()) {
      input = arg;
    } else {
      return usage("unexpected argument '" + arg + "'");
    }
  }
  if (input.empty() || output.empty() || options.model_name.empty()) return usage("missing arguments");

  std::ifstream in(input);
  if (!in) return usage(input + ": cannot open");
  if (!licence_file.empty()) {
    std::ifstream licence(licence_file);
    if (!licence) return usage(licence_file + ": cannot open");
    std::stringstream text;
    text << licence.rdbuf();
    options.licence_text = text.str();
  }
  options.source_name = fs::path(input).filename().string();
  try {
    std::vector<std::string> warnings;
    const pedilab::ztk::Chain chain = pedilab::ztk::parse_chain(in, options.source_name, warnings);
    for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
    const std::string text =
        urdf ? pedilab::ztk::write_urdf(chain, {options.model_name, options.source_name, options.licence_text,
                                                options.rated_torque})
             : pedilab::ztk::write_mjcf(chain, options);
    std::ofstream out(output, std::ios::binary);
    out << text;
    if (!out) {
      std::cerr << output << ": cannot write\n";
      return 1;
    }
  } catch (const pedilab::ztk::ZtkError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  return 0;
}
