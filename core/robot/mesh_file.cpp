#include "core/robot/mesh_file.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#include <fmt/format.h>

namespace pedilab {

namespace {

constexpr std::size_t kStlHeader = 80;
constexpr std::size_t kStlTriangle = 50;  // normal, three vertices (12 floats), attribute count
constexpr std::uint32_t kMaxStlTriangles = 200000;  // MuJoCo 2.2's limit

std::string lower_extension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string triangle_count_problem(std::uint64_t n) {
  if (n >= 1 && n <= kMaxStlTriangles) return "";
  return fmt::format("{} triangles (MuJoCo 2.2 reads 1 to {} from an STL file)", n, kMaxStlTriangles);
}

void append_le32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xffu);
}

void append_float(std::string& out, float f) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof bits);
  append_le32(out, bits);
}

// An ASCII STL ("solid ... facet normal ... outer loop vertex x y z (x3) endloop endfacet ...
// endsolid") as binary STL; "" with `problem` set when it is not one.
std::string binary_from_ascii_stl(const std::string& text, std::string& problem) {
  std::istringstream in(text);
  std::vector<std::array<float, 3>> vertices;
  std::string word;
  while (in >> word) {
    if (word != "vertex") continue;
    std::array<float, 3> v{};
    if (!(in >> v[0] >> v[1] >> v[2])) {
      problem = "malformed ASCII STL (a vertex without three numbers)";
      return "";
    }
    vertices.push_back(v);
  }
  if (vertices.size() % 3 != 0) {
    problem = "malformed ASCII STL (a facet without three vertices)";
    return "";
  }
  const std::uint64_t n = vertices.size() / 3;
  problem = triangle_count_problem(n);
  if (!problem.empty()) return "";
  std::string out(kStlHeader, '\0');
  append_le32(out, static_cast<std::uint32_t>(n));
  for (std::size_t t = 0; t < n; ++t) {
    for (int k = 0; k < 3; ++k) append_float(out, 0.0F);  // normal: MuJoCo computes its own
    for (std::size_t k = 0; k < 3; ++k) {
      for (float c : vertices[3 * t + k]) append_float(out, c);
    }
    out += std::string(2, '\0');
  }
  return out;
}

// A binary STL's triangle count from its header, when the file's size agrees with it.
bool is_binary_stl(const std::string& data, std::uint64_t& triangles) {
  if (data.size() < kStlHeader + 4) return false;
  std::uint32_t n = 0;
  for (int i = 3; i >= 0; --i) n = (n << 8) | static_cast<unsigned char>(data[kStlHeader + static_cast<std::size_t>(i)]);
  triangles = n;
  return data.size() == kStlHeader + 4 + kStlTriangle * static_cast<std::uint64_t>(n);
}

}  // namespace

std::string mesh_format_problem(const std::filesystem::path& file) {
  const std::string ext = lower_extension(file);
  if (ext == ".stl" || ext == ".obj" || ext == ".msh") return "";
  if (ext.empty()) return "no file extension to tell its format (MuJoCo 2.2 reads STL, OBJ and MSH)";
  return fmt::format("unsupported format {} (MuJoCo 2.2 reads STL, OBJ and MSH)", ext);
}

MeshBytes read_mesh_file(const std::filesystem::path& file) {
  MeshBytes mesh;
  mesh.extension = lower_extension(file);
  std::ifstream in(file, std::ios::binary);
  mesh.data.assign(std::istreambuf_iterator<char>(in), {});
  if (!in && !in.eof()) {
    mesh.problem = fmt::format("cannot read {}", file.string());
    return mesh;
  }
  if (mesh.data.empty()) {
    mesh.problem = fmt::format("empty file {}", file.string());
    return mesh;
  }
  if (mesh.extension != ".stl") return mesh;
  std::uint64_t triangles = 0;
  if (is_binary_stl(mesh.data, triangles)) {
    mesh.problem = triangle_count_problem(triangles);
    return mesh;
  }
  const std::size_t start = mesh.data.find_first_not_of(" \t\r\n");
  if (start == std::string::npos || mesh.data.compare(start, 5, "solid") != 0) {
    mesh.problem = "not an STL file (its size does not match a binary STL and it does not start with 'solid')";
    return mesh;
  }
  mesh.data = binary_from_ascii_stl(mesh.data, mesh.problem);
  return mesh;
}

}  // namespace pedilab
