#pragma once
// A mesh file as MuJoCo 2.2 is given it. MuJoCo 2.2.2 reads binary STL, Wavefront OBJ and its own
// MSH, chosen by the extension; it refuses ASCII STL ("perhaps this is an ASCII file?") and knows
// no COLLADA (.dae), glTF or PLY. An ASCII STL is read here and handed over as binary STL
// (same triangles, normals left out: MuJoCo computes its own).

#include <filesystem>
#include <string>

namespace pedilab {

// Empty when MuJoCo 2.2 reads files of this extension (.stl, .obj, .msh, any case), else why not
// ("unsupported format .dae (MuJoCo 2.2 reads STL, OBJ and MSH)").
std::string mesh_format_problem(const std::filesystem::path& file);

struct MeshBytes {
  std::string data;       // what MuJoCo's virtual file system holds for it
  std::string extension;  // ".stl", ".obj" or ".msh": MuJoCo takes the format from it
  std::string problem;    // non-empty: not given to MuJoCo, and why (unreadable, malformed STL, ...)
};

// Reads `file` (which mesh_format_problem accepts) for MuJoCo.
MeshBytes read_mesh_file(const std::filesystem::path& file);

}  // namespace pedilab
