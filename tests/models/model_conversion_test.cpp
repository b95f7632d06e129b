// The ZTK -> MJCF / URDF converter: the committed MJCF and URDF are exactly what the converter makes
// from the committed ZTK, the known defect of the source is repaired (and reported), bad input is refused
// with file, line and key.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "models/tools/mjcf_writer.hpp"
#include "models/tools/ztk_model.hpp"
#include "tests/support/cli_runner.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

const fs::path kModelDir = fs::path(PEDILAB_SOURCE_DIR) / "models" / "ut-mu2";

ztk::Chain parse(const std::string& text, std::vector<std::string>& warnings) {
  std::istringstream in(text);
  return ztk::parse_chain(in, "test.ztk", warnings);
}

std::string error_of(const std::string& text) {
  std::vector<std::string> warnings;
  try {
    parse(text, warnings);
  } catch (const ztk::ZtkError& e) {
    return e.what();
  }
  return "(accepted)";
}

// Runs the converter with the arguments models/CMakeLists.txt uses (plus `extra`) and compares its
// output with the committed file.
void expect_regenerates(const std::string& extra, const std::string& committed_name) {
  const fs::path out = fs::temp_directory_path() / ("pedilab-" + std::to_string(::getpid()) + "-" + committed_name);
  const std::string command = std::string(PEDILAB_ZTK2MJCF) + " " + PEDILAB_UT_MU2_CONVERTER_ARGS + extra +
                              " --output '" + out.string() + "' 2>/dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const std::string regenerated = test::read_file(out);
  fs::remove(out);
  const std::string committed = test::read_file(kModelDir / committed_name);
  ASSERT_FALSE(committed.empty());
  EXPECT_TRUE(regenerated == committed) << "models/ut-mu2/" << committed_name
                                        << " is stale or edited by hand: run `cmake --build <build> --target "
                                           "regenerate-models`";
}

TEST(ModelConversion, ConverterRegeneratesTheCommittedMjcfByteForByte) { expect_regenerates("", "ut-mu2.xml"); }

TEST(ModelConversion, ConverterRegeneratesTheCommittedUrdfByteForByte) {
  expect_regenerates(" --urdf", "ut-mu2.urdf");
}

TEST(ModelConversion, MissingClosingBraceOfTheSourceIsRepairedAndReported) {
  std::ifstream in(kModelDir / "magnum.ztk");
  std::vector<std::string> warnings;
  const ztk::Chain chain = ztk::parse_chain(in, "magnum.ztk", warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("inertia: missing closing '}'"), std::string::npos) << warnings[0];
  const ztk::Link* shoulder = chain.find_link("right_shoulder_flexion");
  ASSERT_NE(shoulder, nullptr);
  EXPECT_DOUBLE_EQ(shoulder->inertia(0, 2), 0.000026);
  EXPECT_DOUBLE_EQ(shoulder->inertia(2, 2), 0.000126);
  EXPECT_DOUBLE_EQ(shoulder->translation.x(), -0.046);  // the frame after the broken block is intact
  int revolute = 0;
  for (const ztk::Link& l : chain.links) revolute += l.joint == ztk::JointType::Revolute;
  EXPECT_EQ(revolute, 20);
}

TEST(ModelConversion, MirroredShapesNegateTheirAxis) {
  std::vector<std::string> warnings;
  const ztk::Chain chain = parse(
      "[zeo::shape]\nname: a\ntype: polyhedron\nvert: 0 1, 2, 3\nvert: 1 -1, 0, 0.5\n"
      "[zeo::shape]\nname: b\nmirror: a z\n"
      "[roki::link]\nname: root\njointtype: float\nshape: a\nshape: b\n"
      "[roki::chain::init]\njoint: root 0, 0, 0, 0, 0, 0\n",
      warnings);
  ASSERT_EQ(chain.shapes.size(), 2u);
  EXPECT_EQ(chain.shapes[1].vertices[0], Eigen::Vector3d(1, 2, -3));
  EXPECT_EQ(chain.shapes[1].vertices[1], Eigen::Vector3d(-1, 0, -0.5));
}

const char* kLink =
    "[roki::link]\nname: trunk\njointtype: float\nmass: 1\n"
    "[roki::link]\nname: leg\njointtype: revolute\nmin: -10\nmax: 10\nmass: 0.5\n"
    "inertia: {\n 1, 0, 0\n 0, 1, 0\n 0, 0, 1\n}\nframe: {\n 1, 0, 0, 0\n 0, 1, 0, 0\n 0, 0, 1, -0.1\n}\n"
    "COM: { 0, 0, -0.05 }\nparent: trunk\n"
    "[roki::chain::init]\njoint: trunk 0, 0, 0.3, 0, 0, 0\n";

TEST(ModelConversion, SmallChainConvertsToHingeWithRadianLimitsAndActuator) {
  std::vector<std::string> warnings;
  const ztk::Chain chain = parse(kLink, warnings);
  EXPECT_TRUE(warnings.empty());
  const std::string mjcf = ztk::write_mjcf(chain, {"tiny", "test.ztk", "", 2.5});
  EXPECT_NE(mjcf.find("<joint name=\"leg\" type=\"hinge\" axis=\"0 0 1\" limited=\"true\" range=\"-0.174532925199 "
                      "0.174532925199\"/>"),
            std::string::npos)
      << mjcf;
  EXPECT_NE(mjcf.find("ctrlrange=\"-2.5 2.5\""), std::string::npos);
  EXPECT_NE(mjcf.find("<body name=\"trunk\" pos=\"0 0 0.3\">"), std::string::npos);
}

TEST(ModelConversion, BadInputNamesFileLineAndKey) {
  std::string text = kLink;
  text.replace(text.find("mass: 0.5"), 9, "mass: 0.5x");
  EXPECT_EQ(error_of(text), "test.ztk:10: mass: '0.5x' is not a finite number");

  text = kLink;
  text.replace(text.find(" 0, 0, 1, -0.1\n}"), 16, " 0, 0, 1\n}");
  EXPECT_NE(error_of(text).find("test.ztk:16: frame: expected 12 numbers, found 11"), std::string::npos) << error_of(text);

  text = kLink;
  text.replace(text.find("parent: trunk"), 13, "parent: torso");
  EXPECT_NE(error_of(text).find("parent: no link named 'torso'"), std::string::npos) << error_of(text);

  text = kLink;
  text.replace(text.find(" 0, 1, 0, 0\n 0, 0, 1"), 20, " 0, 2, 0, 0\n 0, 0, 1");
  EXPECT_NE(error_of(text).find("frame: the rotation part is not a rotation"), std::string::npos) << error_of(text);

  EXPECT_NE(error_of(std::string(kLink) + "[roki::joint]\n").find("unknown section [roki::joint]"), std::string::npos);
  EXPECT_NE(error_of("[roki::link]\nname: x\nstiffness: 3\n").find("test.ztk:3: stiffness: unknown key"),
            std::string::npos);
}

}  // namespace
}  // namespace pedilab
