#include "experiments/run/study/sobol.hpp"

#include <bit>
#include <stdexcept>

#include <fmt/format.h>

namespace pedilab {

namespace {

// Joe & Kuo's new-joe-kuo-6.21201 for dimensions 2..21: degree s of the primitive polynomial, its
// coefficients a (bits of the inner terms) and the initial direction numbers m_1..m_s.
struct Primitive {
  int s;
  unsigned a;
  std::array<unsigned, 8> m;
};

constexpr std::array<Primitive, kMaxSobolDimensions - 1> kJoeKuo{{
    {1, 0, {1}},
    {2, 1, {1, 3}},
    {3, 1, {1, 3, 1}},
    {3, 2, {1, 1, 1}},
    {4, 1, {1, 1, 3, 3}},
    {4, 4, {1, 3, 5, 13}},
    {5, 2, {1, 1, 5, 5, 17}},
    {5, 4, {1, 1, 5, 5, 5}},
    {5, 7, {1, 1, 7, 11, 19}},
    {5, 11, {1, 1, 5, 1, 1}},
    {5, 13, {1, 1, 1, 3, 11}},
    {5, 14, {1, 3, 5, 5, 31}},
    {6, 1, {1, 3, 3, 9, 7, 49}},
    {6, 13, {1, 1, 1, 15, 21, 21}},
    {6, 16, {1, 3, 1, 13, 27, 49}},
    {6, 19, {1, 1, 1, 15, 7, 5}},
    {6, 22, {1, 3, 1, 15, 13, 25}},
    {6, 25, {1, 1, 5, 5, 19, 61}},
    {7, 1, {1, 3, 7, 11, 23, 15, 103}},
    {7, 4, {1, 3, 7, 13, 13, 15, 69}},
}};

}  // namespace

SobolSequence::SobolSequence(int dimensions) : dimensions_(dimensions) {
  if (dimensions < 1 || dimensions > kMaxSobolDimensions) {
    throw std::invalid_argument(fmt::format("a Sobol sequence has 1 to {} dimensions, not {}", kMaxSobolDimensions,
                                            dimensions));
  }
  directions_.resize(static_cast<std::size_t>(dimensions));
  for (int i = 0; i < kBits; ++i) directions_[0][static_cast<std::size_t>(i)] = std::uint64_t{1} << (kBits - 1 - i);
  for (int d = 1; d < dimensions; ++d) {
    const Primitive& p = kJoeKuo[static_cast<std::size_t>(d - 1)];
    auto& v = directions_[static_cast<std::size_t>(d)];
    for (int i = 0; i < kBits; ++i) {
      if (i < p.s) {
        v[static_cast<std::size_t>(i)] = static_cast<std::uint64_t>(p.m[static_cast<std::size_t>(i)]) << (kBits - 1 - i);
        continue;
      }
      // v_i = a_1 v_{i-1} ^ ... ^ a_{s-1} v_{i-s+1} ^ v_{i-s} ^ (v_{i-s} >> s)
      std::uint64_t x = v[static_cast<std::size_t>(i - p.s)] ^ (v[static_cast<std::size_t>(i - p.s)] >> p.s);
      for (int k = 1; k < p.s; ++k) {
        if ((p.a >> (p.s - 1 - k)) & 1u) x ^= v[static_cast<std::size_t>(i - k)];
      }
      v[static_cast<std::size_t>(i)] = x;
    }
  }
  state_.assign(static_cast<std::size_t>(dimensions), 0);
  point_.assign(static_cast<std::size_t>(dimensions), 0.0);
}

const std::vector<double>& SobolSequence::next() {
  if (index_ > 0) {
    // Gray code: point n differs from point n-1 by the direction of the lowest zero bit of n-1.
    const int c = std::countr_one(index_ - 1);
    if (c >= kBits) throw std::length_error("Sobol sequence exhausted");
    for (int d = 0; d < dimensions_; ++d) {
      state_[static_cast<std::size_t>(d)] ^= directions_[static_cast<std::size_t>(d)][static_cast<std::size_t>(c)];
    }
  }
  for (int d = 0; d < dimensions_; ++d) {
    point_[static_cast<std::size_t>(d)] =
        static_cast<double>(state_[static_cast<std::size_t>(d)]) / static_cast<double>(std::uint64_t{1} << kBits);
  }
  ++index_;
  return point_;
}

}  // namespace pedilab
