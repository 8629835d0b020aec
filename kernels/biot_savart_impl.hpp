#pragma once
// The Biot-Savart kernel's code (kernels/biot_savart.hpp), for the scalar reference and for each
// instruction set of kernels/simd_archs.hpp. Included by kernels/biot_savart.cpp and by the
// per-architecture translation units kernels/arch/biot_savart_<arch>.cpp only. Everything here is
// a template on the architecture (the scalar reference uses ScalarTag, kernels/simd_archs.hpp).
#include <cmath>
#include <numbers>
#include <xsimd/xsimd.hpp>

#include "kernels/biot_savart.hpp"
#include "kernels/biot_savart_dispatch.hpp"

namespace rs::kernels::detail {

// Keeps 1 / |r1| finite when a point sits on an end point (the velocity is zero there: c = 0).
inline constexpr double kTiny = 1e-300;
inline constexpr double kInv4Pi = 0.25 / std::numbers::pi;

template <class Arch>
inline double fma_(Arch, double a, double b, double c) {
  return std::fma(a, b, c);
}
template <class Arch, class A>
inline xsimd::batch<double, A> fma_(Arch, xsimd::batch<double, A> a, xsimd::batch<double, A> b,
                                    xsimd::batch<double, A> c) {
  return xsimd::fma(a, b, c);
}

// One segment at one point, per unit circulation, for double and xsimd batches alike: the same
// operations in the same order, so a lane of a vector version equals the scalar one bit for bit and
// only the order of the sums over segments differs. Written as
//   f = [(r0 . r1) |r2| - (r0 . r2) |r1|] / (|r1| |r2| D),   D = |c|^2 + k (Scully),
//                                                            D = sqrt(|c|^4 + k^2) (Vatistas),
// k = rc^2 |r0|^2, velocity = f c / (4 pi): three square roots and one division per interaction,
// 71 floating-point operations (an FMA counted as 2; bench/bench_biot_savart.cpp).
template <VortexCore Core, class Arch, class T>
inline void unit_velocity(Arch a, T ax, T ay, T az, T bx, T by, T bz, T rc, T px, T py, T pz, T& u, T& v,
                          T& w) {
  using std::sqrt;
  using xsimd::sqrt;
  const T r1x = px - ax, r1y = py - ay, r1z = pz - az;
  const T r2x = px - bx, r2y = py - by, r2z = pz - bz;
  const T r0x = bx - ax, r0y = by - ay, r0z = bz - az;
  const T cx = fma_(a, r1y, r2z, -(r1z * r2y));
  const T cy = fma_(a, r1z, r2x, -(r1x * r2z));
  const T cz = fma_(a, r1x, r2y, -(r1y * r2x));
  const T c2 = fma_(a, cx, cx, fma_(a, cy, cy, cz * cz));
  const T n1 = sqrt(fma_(a, r1x, r1x, fma_(a, r1y, r1y, fma_(a, r1z, r1z, T(kTiny)))));
  const T n2 = sqrt(fma_(a, r2x, r2x, fma_(a, r2y, r2y, fma_(a, r2z, r2z, T(kTiny)))));
  const T d1 = fma_(a, r0x, r1x, fma_(a, r0y, r1y, r0z * r1z));
  const T d2 = fma_(a, r0x, r2x, fma_(a, r0y, r2y, r0z * r2z));
  const T l2 = fma_(a, r0x, r0x, fma_(a, r0y, r0y, r0z * r0z));
  const T k = rc * rc * l2;
  T den;
  if constexpr (Core == VortexCore::scully)
    den = c2 + k;
  else
    den = sqrt(fma_(a, c2, c2, k * k));
  const T f = T(kInv4Pi) * fma_(a, d1, n2, -(d2 * n1)) / (n1 * n2 * den);
  u = f * cx;
  v = f * cy;
  w = f * cz;
}

// Segment j at point i, scalar.
template <VortexCore Core, class Arch>
inline void unit_velocity_at(Arch a, const SegmentSet& s, std::size_t j, const PointSet& p, std::size_t i,
                             double& u, double& v, double& w) {
  unit_velocity<Core>(a, s.ax[j], s.ay[j], s.az[j], s.bx[j], s.by[j], s.bz[j], s.core[j], p.x[i], p.y[i],
                      p.z[i], u, v, w);
}

template <VortexCore Core>
void velocity_scalar(const SegmentSet& s, const PointSet& p, const VelocitySet& out) {
  const ScalarTag a;
  for (std::size_t i = 0; i < p.count; ++i) {
    double su = 0.0, sv = 0.0, sw = 0.0;
    for (std::size_t j = 0; j < s.count; ++j) {
      double u, v, w;
      unit_velocity_at<Core>(a, s, j, p, i, u, v, w);
      su = fma_(a, s.gamma[j], u, su);
      sv = fma_(a, s.gamma[j], v, sv);
      sw = fma_(a, s.gamma[j], w, sw);
    }
    out.u[i] += su;
    out.v[i] += sv;
    out.w[i] += sw;
  }
}

template <VortexCore Core>
void coefficients_scalar(const SegmentSet& s, const PointSet& p, double* cx, double* cy, double* cz) {
  const ScalarTag a;
  for (std::size_t i = 0; i < p.count; ++i)
    for (std::size_t j = 0; j < s.count; ++j) {
      const std::size_t o = i * s.count + j;
      unit_velocity_at<Core>(a, s, j, p, i, cx[o], cy[o], cz[o]);
    }
}

template <VortexCore Core, class Arch>
void velocity_simd(Arch a, const SegmentSet& s, const PointSet& p, const VelocitySet& out) {
  using B = xsimd::batch<double, Arch>;
  constexpr std::size_t W = B::size;
  const std::size_t full = s.count - s.count % W;
  for (std::size_t i = 0; i < p.count; ++i) {
    const B px(p.x[i]), py(p.y[i]), pz(p.z[i]);
    B su(0.0), sv(0.0), sw(0.0);
    for (std::size_t j = 0; j < full; j += W) {
      B u, v, w;
      unit_velocity<Core>(a, B::load_unaligned(s.ax + j), B::load_unaligned(s.ay + j),
                          B::load_unaligned(s.az + j), B::load_unaligned(s.bx + j),
                          B::load_unaligned(s.by + j), B::load_unaligned(s.bz + j),
                          B::load_unaligned(s.core + j), px, py, pz, u, v, w);
      const B g = B::load_unaligned(s.gamma + j);
      su = fma_(a, g, u, su);
      sv = fma_(a, g, v, sv);
      sw = fma_(a, g, w, sw);
    }
    double tu = xsimd::hadd(su), tv = xsimd::hadd(sv), tw = xsimd::hadd(sw);
    for (std::size_t j = full; j < s.count; ++j) {
      double u, v, w;
      unit_velocity_at<Core>(a, s, j, p, i, u, v, w);
      tu = fma_(a, s.gamma[j], u, tu);
      tv = fma_(a, s.gamma[j], v, tv);
      tw = fma_(a, s.gamma[j], w, tw);
    }
    out.u[i] += tu;
    out.v[i] += tv;
    out.w[i] += tw;
  }
}

template <VortexCore Core, class Arch>
void coefficients_simd(Arch a, const SegmentSet& s, const PointSet& p, double* cx, double* cy, double* cz) {
  using B = xsimd::batch<double, Arch>;
  constexpr std::size_t W = B::size;
  const std::size_t full = s.count - s.count % W;
  for (std::size_t i = 0; i < p.count; ++i) {
    const B px(p.x[i]), py(p.y[i]), pz(p.z[i]);
    double *ox = cx + i * s.count, *oy = cy + i * s.count, *oz = cz + i * s.count;
    for (std::size_t j = 0; j < full; j += W) {
      B u, v, w;
      unit_velocity<Core>(a, B::load_unaligned(s.ax + j), B::load_unaligned(s.ay + j),
                          B::load_unaligned(s.az + j), B::load_unaligned(s.bx + j),
                          B::load_unaligned(s.by + j), B::load_unaligned(s.bz + j),
                          B::load_unaligned(s.core + j), px, py, pz, u, v, w);
      u.store_unaligned(ox + j);
      v.store_unaligned(oy + j);
      w.store_unaligned(oz + j);
    }
    for (std::size_t j = full; j < s.count; ++j) unit_velocity_at<Core>(a, s, j, p, i, ox[j], oy[j], oz[j]);
  }
}

// The vector kernels as functors of the architecture, for rs::kernels::dispatch (kernels/simd_archs.hpp).
template <class Arch>
void BiotSavartVelocity::operator()(Arch a, VortexCore core, const SegmentSet& s, const PointSet& p,
                                    const VelocitySet& out) const {
  if (core == VortexCore::scully)
    velocity_simd<VortexCore::scully>(a, s, p, out);
  else
    velocity_simd<VortexCore::vatistas>(a, s, p, out);
}

template <class Arch>
void BiotSavartCoefficients::operator()(Arch a, VortexCore core, const SegmentSet& s, const PointSet& p,
                                        double* cx, double* cy, double* cz) const {
  if (core == VortexCore::scully)
    coefficients_simd<VortexCore::scully>(a, s, p, cx, cy, cz);
  else
    coefficients_simd<VortexCore::vatistas>(a, s, p, cx, cy, cz);
}

}  // namespace rs::kernels::detail
