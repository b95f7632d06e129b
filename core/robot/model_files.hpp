#pragma once
// The files MuJoCo 2.2 reads for an MJCF: the file itself, every <include file> (recursively,
// relative to the main file's folder, as MuJoCo resolves them), and the asset files: <mesh>,
// <skin> and <hfield> files under the compiler's meshdir, <texture> files (file, fileright ...
// fileback) under its texturedir, each relative to the main file's folder unless absolute, the
// names stripped to their last part with <compiler strippath="true">. (MuJoCo 2.2 has no
// assetdir: it refuses the attribute.) For the journal's fingerprint of a run's inputs.

#include <filesystem>
#include <vector>

namespace pedilab {

// Absolute and lexically normal, the main file first, each once, in the order MuJoCo meets them.
// An unreadable or malformed file ends the scan where it is (MuJoCo has refused it already).
std::vector<std::filesystem::path> mjcf_files(const std::filesystem::path& mjcf);

}  // namespace pedilab
