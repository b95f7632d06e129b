#pragma once
// Where a URDF's mesh file names point: `package://NAME/REST` through a search path of folders (as
// ROS's ROS_PACKAGE_PATH), `file://PATH` and plain paths against the URDF's folder when relative.
//
// The package rule: NAME is the folder NAME directly under one of the search folders (a package.xml
// in it is not required), or a search folder that is itself named NAME; the first folder in search
// order that has one wins, as in ROS, whether or not it holds REST. Search order: the folders given
// (`--package-path DIR`, repeatable), then those of the environment variable PEDILAB_PACKAGE_PATH
// (colon-separated; empty entries skipped). Nothing is searched recursively.

#include <filesystem>
#include <string>
#include <vector>

namespace pedilab {

// The folders `package://` URIs are looked up in: `given`, then PEDILAB_PACKAGE_PATH's.
std::vector<std::filesystem::path> package_search_path(const std::vector<std::filesystem::path>& given);

// A mesh file name resolved: the file (absolute, lexically normal) or, when it does not resolve,
// why not (e.g. "file not found: /abs/path", "package 'p' not found in the package path (...)").
struct ResolvedFile {
  std::filesystem::path file;
  std::string problem;  // empty: `file` exists and is a regular file
};

// Resolves `uri` (package://, file:// or a path) against `base` (the URDF's folder) and `search`
// (package_search_path()).
ResolvedFile resolve_model_file(const std::string& uri, const std::filesystem::path& base,
                                const std::vector<std::filesystem::path>& search);

}  // namespace pedilab
