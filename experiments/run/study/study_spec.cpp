#include "experiments/run/study/study_spec.hpp"

#include <fmt/format.h>

namespace pedilab {

const char* to_string(StudyMethod method) {
  switch (method) {
    case StudyMethod::Grid: return "grid";
    case StudyMethod::Random: return "random";
    case StudyMethod::LatinHypercube: return "lhs";
    case StudyMethod::Sobol: return "sobol";
    case StudyMethod::Bobyqa: return "bobyqa";
    case StudyMethod::Sbplx: return "sbplx";
    case StudyMethod::Crs2: return "crs2";
    case StudyMethod::Isres: return "isres";
    case StudyMethod::DirectL: return "direct-l";
    case StudyMethod::Esch: return "esch";
    case StudyMethod::Mlsl: return "mlsl";
  }
  return "?";
}

bool is_sampler(StudyMethod method) {
  return method == StudyMethod::Grid || method == StudyMethod::Random || method == StudyMethod::LatinHypercube ||
         method == StudyMethod::Sobol;
}

std::string StudyVariable::dimension_name(std::size_t i) const {
  return dimensions() > 1 ? fmt::format("{}.q{}", key, i + 1) : key;
}

std::size_t StudySpec::dimensions() const {
  std::size_t n = 0;
  for (const StudyVariable& v : variables) n += v.dimensions();
  return n;
}

std::vector<std::string> StudySpec::dimension_names() const {
  std::vector<std::string> out;
  for (const StudyVariable& v : variables) {
    for (std::size_t i = 0; i < v.dimensions(); ++i) out.push_back(v.dimension_name(i));
  }
  return out;
}

}  // namespace pedilab
