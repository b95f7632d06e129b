#pragma once
// What a reader needs to reproduce a run: machine, commit, compiler, dependency versions.

#include <string>
#include <utility>
#include <vector>

namespace pedilab {

std::vector<std::pair<std::string, std::string>> describe_environment(int ranks, int threads);

}  // namespace pedilab
