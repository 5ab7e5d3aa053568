#pragma once
// Small fixed-size float vectors for the scalar API. Hot paths use structure-of-arrays batches
// (see noise/batch.h), not arrays of these.
#include <array>
#include <cmath>
#include <cstddef>

namespace proctex {

template <int N>
struct Vec {
  std::array<float, N> v{};
  constexpr float& operator[](int i) { return v[static_cast<std::size_t>(i)]; }
  constexpr float operator[](int i) const { return v[static_cast<std::size_t>(i)]; }
  friend constexpr Vec operator+(Vec a, const Vec& b) {
    for (int i = 0; i < N; ++i) a[i] += b[i];
    return a;
  }
  friend constexpr Vec operator-(Vec a, const Vec& b) {
    for (int i = 0; i < N; ++i) a[i] -= b[i];
    return a;
  }
  friend constexpr Vec operator*(Vec a, float s) {
    for (int i = 0; i < N; ++i) a[i] *= s;
    return a;
  }
  friend constexpr Vec operator*(float s, Vec a) { return a * s; }
  friend constexpr bool operator==(const Vec&, const Vec&) = default;
};

using Vec1f = Vec<1>;
using Vec2f = Vec<2>;
using Vec3f = Vec<3>;
using Vec4f = Vec<4>;

template <int N>
constexpr float dot(const Vec<N>& a, const Vec<N>& b) {
  float s = 0;
  for (int i = 0; i < N; ++i) s += a[i] * b[i];
  return s;
}

template <int N>
float length(const Vec<N>& a) {
  return std::sqrt(dot(a, a));
}

}  // namespace proctex
