// Small 3-D vector and symmetric-matrix types used by the engine. Templated on the scalar so
// that tests can re-run the same kernel in long double as a rounding reference.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace luxbound {

template <class T>
struct Vec3T {
  T x = 0, y = 0, z = 0;

  constexpr Vec3T() = default;
  constexpr Vec3T(T x_, T y_, T z_) : x(x_), y(y_), z(z_) {}
  template <class U>
  explicit constexpr Vec3T(const Vec3T<U>& o) : x(T(o.x)), y(T(o.y)), z(T(o.z)) {}

  constexpr T operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  constexpr Vec3T operator+(const Vec3T& o) const { return {x + o.x, y + o.y, z + o.z}; }
  constexpr Vec3T operator-(const Vec3T& o) const { return {x - o.x, y - o.y, z - o.z}; }
  constexpr Vec3T operator-() const { return {-x, -y, -z}; }
  constexpr Vec3T operator*(T s) const { return {x * s, y * s, z * s}; }
  constexpr Vec3T operator/(T s) const { return {x / s, y / s, z / s}; }
  constexpr Vec3T& operator+=(const Vec3T& o) { return *this = *this + o; }
  constexpr Vec3T& operator-=(const Vec3T& o) { return *this = *this - o; }
  constexpr bool operator==(const Vec3T&) const = default;
};

template <class T>
constexpr Vec3T<T> operator*(T s, const Vec3T<T>& v) {
  return v * s;
}
template <class T>
constexpr T dot(const Vec3T<T>& a, const Vec3T<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
constexpr Vec3T<T> cross(const Vec3T<T>& a, const Vec3T<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
T norm(const Vec3T<T>& a) {
  using std::sqrt;
  return sqrt(dot(a, a));
}
template <class T>
T max_abs(const Vec3T<T>& a) {
  using std::fabs;
  return std::max({fabs(a.x), fabs(a.y), fabs(a.z)});
}
template <class T>
bool is_finite(const Vec3T<T>& a) {
  using std::isfinite;
  return isfinite(a.x) && isfinite(a.y) && isfinite(a.z);
}

// Symmetric 3x3 matrix stored in full (clarity over a packed layout).
template <class T>
struct Mat3T {
  std::array<std::array<T, 3>, 3> m{};

  constexpr T operator()(int r, int c) const { return m[r][c]; }
  constexpr T& operator()(int r, int c) { return m[r][c]; }
  constexpr Mat3T& operator+=(const Mat3T& o) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m[r][c] += o.m[r][c];
    return *this;
  }
  constexpr Mat3T operator*(T s) const {
    Mat3T out = *this;
    for (auto& row : out.m)
      for (auto& v : row) v *= s;
    return out;
  }
  constexpr Vec3T<T> operator*(const Vec3T<T>& v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
  }
  static constexpr Mat3T identity() {
    Mat3T out;
    out.m[0][0] = out.m[1][1] = out.m[2][2] = 1;
    return out;
  }
  // Q(a, b) = a b^T + b a^T.
  static constexpr Mat3T sym_outer(const Vec3T<T>& a, const Vec3T<T>& b) {
    Mat3T out;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) out.m[r][c] = a[r] * b[c] + b[r] * a[c];
    return out;
  }
};

using Vec3 = Vec3T<double>;
using Mat3 = Mat3T<double>;

// 2-D helpers for work inside a receiver plane.
struct Vec2 {
  double x = 0, y = 0;
  constexpr Vec2 operator+(const Vec2& o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(const Vec2& o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
};
constexpr double dot(const Vec2& a, const Vec2& b) { return a.x * b.x + a.y * b.y; }
constexpr double cross(const Vec2& a, const Vec2& b) { return a.x * b.y - a.y * b.x; }

}  // namespace luxbound
