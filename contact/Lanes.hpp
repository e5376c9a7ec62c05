#pragma once
// The number type the contact laws are written in. Each law is one template over a lane type
// S: S = double evaluates one contact (tests, wall contacts), S = Lanes evaluates kLanes
// contacts at once in SIMD registers (the engine's bead-pair loop, docs/performance.md
// "Contacts in batches"). A law is branch-free per lane: where a scalar law would branch it
// computes both sides and picks per lane with select(); a rare side is computed only when
// any() lane needs it. Every lane runs exactly the operations of the scalar law in the same
// order, so a batch gives the same bits as one contact at a time (tests/contact/
// test_lanes.cpp, tests/engine/test_batched_forces.cpp); the build keeps -ffp-contract=off so
// no compiler target fuses a multiply-add in one path and not in the other.
//
// Vectors: Eigen::Vector3d for S = double (the engine's state type), Vec3<Lanes> for a batch.
// Both are used only through the free functions below (dot, cross, squared_norm, select), so
// the order of every sum is fixed here and not by Eigen's reductions.
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

// The contact laws are small functions composed into one per-contact pipeline that runs
// millions of times a second; this makes sure the compiler inlines them into the force loop.
#ifndef TUMBLE_INLINE
#if defined(__GNUC__)
#define TUMBLE_INLINE inline __attribute__((always_inline))
#else
#define TUMBLE_INLINE inline
#endif
#endif

namespace tumble {

// Contacts per batch: one SIMD register of doubles for the build's target (TUMBLE_NATIVE, on
// by default, builds for the CPU it is built on; x86-64 without it has SSE2).
// AVX-512's 8 lanes measured slower than 4 on the development VM (5.2 against 5.9 M
// particle-steps/s on drum100, 1 thread), so an AVX-512 build keeps 4.
#if !defined(TUMBLE_LANES)
#if defined(__AVX__)
#define TUMBLE_LANES 4
#else
#define TUMBLE_LANES 2
#endif
#endif
inline constexpr int kLanes = TUMBLE_LANES;

// kLanes doubles in the compiler's vector extension (GCC and clang): arithmetic maps to SIMD
// instructions of whatever target the build has (SSE2 at least on x86-64), with no library
// call that the inliner could leave behind in a large loop.
struct LaneMask {
  using Bits = long long __attribute__((vector_size(8 * kLanes)));
  Bits bits;  // all ones or all zeros per lane
  TUMBLE_INLINE LaneMask operator!() const { return {~bits}; }
  TUMBLE_INLINE LaneMask operator&&(const LaneMask& o) const { return {bits & o.bits}; }
  TUMBLE_INLINE LaneMask operator||(const LaneMask& o) const { return {bits | o.bits}; }
};

struct Lanes {
  using Values = double __attribute__((vector_size(8 * kLanes)));
  Values v;
  Lanes() = default;
  TUMBLE_INLINE Lanes(double x) : v(Values{} + x) {}  // every lane x
  TUMBLE_INLINE Lanes(Values values) : v(values) {}
  // Lane l from value_of_lane(l).
  template <class F, class = decltype(std::declval<F>()(0))>
  TUMBLE_INLINE explicit Lanes(F&& value_of_lane) {
    for (int l = 0; l < kLanes; ++l) v[l] = value_of_lane(l);
  }
  TUMBLE_INLINE double operator[](int l) const { return v[l]; }
  TUMBLE_INLINE Lanes operator-() const { return {-v}; }
  TUMBLE_INLINE Lanes& operator+=(const Lanes& o) { v += o.v; return *this; }
  TUMBLE_INLINE friend Lanes operator+(const Lanes& a, const Lanes& b) { return {a.v + b.v}; }
  TUMBLE_INLINE friend Lanes operator-(const Lanes& a, const Lanes& b) { return {a.v - b.v}; }
  TUMBLE_INLINE friend Lanes operator*(const Lanes& a, const Lanes& b) { return {a.v * b.v}; }
  TUMBLE_INLINE friend Lanes operator/(const Lanes& a, const Lanes& b) { return {a.v / b.v}; }
  TUMBLE_INLINE friend LaneMask operator<(const Lanes& a, const Lanes& b) { return {a.v < b.v}; }
  TUMBLE_INLINE friend LaneMask operator>(const Lanes& a, const Lanes& b) { return {a.v > b.v}; }
  TUMBLE_INLINE friend LaneMask operator==(const Lanes& a, const Lanes& b) { return {a.v == b.v}; }
};

// A 3-vector of lanes: component c of lane l is c[l]. Frames and units are the scalar law's.
template <class S>
struct Vec3 {
  S x, y, z;
};

template <class S> struct LaneTypes;
template <> struct LaneTypes<double> {
  using Vec = Eigen::Vector3d;
  using Mask = bool;
};
template <> struct LaneTypes<Lanes> {
  using Vec = Vec3<Lanes>;
  using Mask = LaneMask;
};
template <class S> using VecOf = typename LaneTypes<S>::Vec;
template <class S> using MaskOf = typename LaneTypes<S>::Mask;

// --- one contact --------------------------------------------------------------------------
TUMBLE_INLINE double dot(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return a.x() * b.x() + a.y() * b.y() + a.z() * b.z();
}
TUMBLE_INLINE double squared_norm(const Eigen::Vector3d& a) { return dot(a, a); }
TUMBLE_INLINE Eigen::Vector3d cross(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return {a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(), a.x() * b.y() - a.y() * b.x()};
}
TUMBLE_INLINE double select(bool m, double a, double b) { return m ? a : b; }
TUMBLE_INLINE Eigen::Vector3d select(bool m, const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return m ? a : b; }
TUMBLE_INLINE bool any(bool m) { return m; }
TUMBLE_INLINE double lane_sqrt(double v) { return std::sqrt(v); }
TUMBLE_INLINE double lane_max(double a, double b) { return std::max(a, b); }
TUMBLE_INLINE double lane_min(double a, double b) { return std::min(a, b); }
template <class S> VecOf<S> zero_vector();
template <> TUMBLE_INLINE Eigen::Vector3d zero_vector<double>() { return Eigen::Vector3d::Zero(); }

// --- kLanes contacts ----------------------------------------------------------------------
TUMBLE_INLINE Vec3<Lanes> operator+(const Vec3<Lanes>& a, const Vec3<Lanes>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
TUMBLE_INLINE Vec3<Lanes> operator-(const Vec3<Lanes>& a, const Vec3<Lanes>& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
TUMBLE_INLINE Vec3<Lanes> operator-(const Vec3<Lanes>& a) { return {-a.x, -a.y, -a.z}; }
TUMBLE_INLINE Vec3<Lanes> operator*(const Vec3<Lanes>& a, const Lanes& s) { return {a.x * s, a.y * s, a.z * s}; }
TUMBLE_INLINE Vec3<Lanes> operator*(const Lanes& s, const Vec3<Lanes>& a) { return {s * a.x, s * a.y, s * a.z}; }
TUMBLE_INLINE Vec3<Lanes> operator/(const Vec3<Lanes>& a, const Lanes& s) { return {a.x / s, a.y / s, a.z / s}; }
TUMBLE_INLINE Lanes dot(const Vec3<Lanes>& a, const Vec3<Lanes>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
TUMBLE_INLINE Lanes squared_norm(const Vec3<Lanes>& a) { return dot(a, a); }
TUMBLE_INLINE Vec3<Lanes> cross(const Vec3<Lanes>& a, const Vec3<Lanes>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
TUMBLE_INLINE Lanes select(const LaneMask& m, const Lanes& a, const Lanes& b) {
  using Bits = LaneMask::Bits;
  Bits ab, bb;
  std::memcpy(&ab, &a.v, sizeof ab);
  std::memcpy(&bb, &b.v, sizeof bb);
  const Bits r = (ab & m.bits) | (bb & ~m.bits);
  Lanes out;
  std::memcpy(&out.v, &r, sizeof r);
  return out;
}
TUMBLE_INLINE Vec3<Lanes> select(const LaneMask& m, const Vec3<Lanes>& a, const Vec3<Lanes>& b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}
TUMBLE_INLINE bool any(const LaneMask& m) {
  long long set = 0;
  for (int l = 0; l < kLanes; ++l) set |= m.bits[l];
  return set != 0;
}
TUMBLE_INLINE Lanes lane_sqrt(const Lanes& x) {
#if TUMBLE_LANES == 2 && defined(__SSE2__)
  return {__builtin_ia32_sqrtpd(x.v)};
#elif TUMBLE_LANES == 4 && defined(__AVX__)
  return {__builtin_ia32_sqrtpd256(x.v)};
#endif
  Lanes r;  // the compiler turns this into the target's packed square root
  for (int l = 0; l < kLanes; ++l) r.v[l] = std::sqrt(x.v[l]);
  return r;
}
// As std::max(a, b) lane by lane: (a < b) ? b : a.
TUMBLE_INLINE Lanes lane_max(const Lanes& a, const Lanes& b) { return select(a < b, b, a); }
TUMBLE_INLINE Lanes lane_min(const Lanes& a, const Lanes& b) { return select(b < a, b, a); }
template <> TUMBLE_INLINE Vec3<Lanes> zero_vector<Lanes>() { return {Lanes(0.0), Lanes(0.0), Lanes(0.0)}; }

}  // namespace tumble
