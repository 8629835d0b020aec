// The straight-segment Biot-Savart kernel (kernels/biot_savart.hpp). References: the closed form of a
// finite segment, u = Gamma / (4 pi d) (cos theta1 - cos theta2) about the segment (Katz & Plotkin
// 2.68; Leishman ch. 10), times the core factor h^2 / (rc^(2n) + h^(2n))^(1/n) (Scully n = 1, Vatistas
// n = 2); a circular vortex ring's centre velocity Gamma / (2 R) and on-axis velocity
// Gamma R^2 / (2 (R^2 + z^2)^(3/2)); additivity (two collinear halves); the scalar reference.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "kernels/biot_savart.hpp"

namespace {
using namespace rs::kernels;
constexpr double pi = std::numbers::pi;

struct Segs {
  std::vector<double> ax, ay, az, bx, by, bz, g, rc;
  void add(std::array<double, 3> a, std::array<double, 3> b, double gamma, double core) {
    ax.push_back(a[0]), ay.push_back(a[1]), az.push_back(a[2]);
    bx.push_back(b[0]), by.push_back(b[1]), bz.push_back(b[2]);
    g.push_back(gamma), rc.push_back(core);
  }
  SegmentSet view() const {
    return {ax.size(), ax.data(), ay.data(), az.data(), bx.data(), by.data(), bz.data(), g.data(), rc.data()};
  }
};
struct Pts {
  std::vector<double> x, y, z;
  void add(std::array<double, 3> p) { x.push_back(p[0]), y.push_back(p[1]), z.push_back(p[2]); }
  PointSet view() const { return {x.size(), x.data(), y.data(), z.data()}; }
};
struct Vel {
  std::vector<double> u, v, w;
  explicit Vel(std::size_t n) : u(n, 0.0), v(n, 0.0), w(n, 0.0) {}
  VelocitySet view() { return {u.data(), v.data(), w.data()}; }
};

using V3 = std::array<double, 3>;
V3 sub(V3 a, V3 b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
V3 cross(V3 a, V3 b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(V3 a, V3 b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double norm(V3 a) {
  return std::sqrt(dot(a, a));
}

// The textbook closed form with the core factor, written from the angles: an independent formula.
V3 closed_form(VortexCore core, V3 a, V3 b, double gamma, double rc, V3 p) {
  const V3 r0 = sub(b, a), r1 = sub(p, a), r2 = sub(p, b);
  const V3 n = cross(r0, r1);
  const double d = norm(n) / norm(r0);  // distance from the segment's line
  const double cos1 = dot(r0, r1) / (norm(r0) * norm(r1)), cos2 = dot(r0, r2) / (norm(r0) * norm(r2));
  const double k = core == VortexCore::scully ? d * d / (rc * rc + d * d)
                                              : d * d / std::sqrt(std::pow(rc, 4) + std::pow(d, 4));
  const double mag = gamma / (4.0 * pi * d) * (cos1 - cos2) * k;
  const double s = mag / norm(n);
  return {s * n[0], s * n[1], s * n[2]};
}

V3 kernel_at(VortexCore core, const Segs& s, V3 p, bool simd) {
  Pts pts;
  pts.add(p);
  Vel out(1);
  if (simd)
    induced_velocity_simd(core, s.view(), pts.view(), out.view());
  else
    induced_velocity_scalar(core, s.view(), pts.view(), out.view());
  return {out.u[0], out.v[0], out.w[0]};
}

TEST(BiotSavart, MatchesTheClosedFormFarFromAndNearTheCore) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const auto core : {VortexCore::scully, VortexCore::vatistas}) {
    for (int t = 0; t < 200; ++t) {
      const V3 a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)};
      V3 p{u(rng), u(rng), u(rng)};
      const double rc = t % 2 ? 1e-3 : 0.2;  // far from the core (d >> rc) or inside it
      Segs s;
      s.add(a, b, 0.7, rc);
      const V3 ref = closed_form(core, a, b, 0.7, rc, p);
      for (bool simd : {false, true}) {
        const V3 got = kernel_at(core, s, p, simd);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], ref[c], 1e-11 * (norm(ref) + 1e-12)) << t << " " << c;
      }
    }
  }
}

// At a distance d from the middle of a long segment the velocity tends to Gamma / (2 pi d) (the
// infinite line) times the core factor, and the core removes the singularity: zero on the line.
TEST(BiotSavart, LongSegmentAndTheCore) {
  Segs s;
  s.add({0, 0, -1e4}, {0, 0, 1e4}, 1.0, 0.05);
  for (const auto core : {VortexCore::scully, VortexCore::vatistas}) {
    for (double d : {0.01, 0.05, 0.2, 1.0}) {
      const V3 v = kernel_at(core, s, {d, 0, 0}, true);
      const double k = core == VortexCore::scully
                           ? d * d / (0.0025 + d * d)
                           : d * d / std::sqrt(0.05 * 0.05 * 0.05 * 0.05 + d * d * d * d);
      EXPECT_NEAR(v[1], k / (2.0 * pi * d), 1e-8) << d;  // +y: right-handed about +z
      EXPECT_NEAR(v[0], 0.0, 1e-14);
      EXPECT_NEAR(v[2], 0.0, 1e-14);
    }
    const V3 on = kernel_at(core, s, {0, 0, 3.0}, true);
    const V3 at_end = kernel_at(core, s, {0, 0, 1e4}, true);
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(on[c], 0.0);
      EXPECT_TRUE(std::isfinite(at_end[c]));
    }
  }
}

TEST(BiotSavart, TwoCollinearHalvesEqualTheWhole) {
  const V3 a{0.1, -0.3, 0.2}, b{0.9, 0.4, -0.5}, m{0.5, 0.05, -0.15};
  Segs whole, halves;
  whole.add(a, b, 1.3, 0.02);
  halves.add(a, m, 1.3, 0.02);
  halves.add(m, b, 1.3, 0.02);
  const V3 p{0.3, 0.6, 0.4};
  const V3 w = kernel_at(VortexCore::vatistas, whole, p, false);
  const V3 h = kernel_at(VortexCore::vatistas, halves, p, false);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(w[c], h[c], 1e-13 * norm(w));
}

// A ring of radius R as a polygon of N segments: the polygon's error is O((pi / N)^2).
TEST(BiotSavart, VortexRingCentreAndAxis) {
  const int n = 2000;
  const double R = 0.8, gamma = 2.0;
  Segs ring;
  for (int k = 0; k < n; ++k) {
    const double t0 = 2 * pi * k / n, t1 = 2 * pi * (k + 1) / n;
    ring.add({R * std::cos(t0), R * std::sin(t0), 0}, {R * std::cos(t1), R * std::sin(t1), 0}, gamma, 1e-3);
  }
  const V3 c = kernel_at(VortexCore::vatistas, ring, {0, 0, 0}, true);
  EXPECT_NEAR(c[2], gamma / (2 * R), 1e-5 * gamma / (2 * R));
  for (double z : {0.3, 1.0, 2.5}) {
    const V3 v = kernel_at(VortexCore::vatistas, ring, {0, 0, z}, true);
    const double ref = gamma * R * R / (2 * std::pow(R * R + z * z, 1.5));
    EXPECT_NEAR(v[2], ref, 1e-5 * ref) << z;
    EXPECT_NEAR(v[0], 0.0, 1e-12);
    EXPECT_NEAR(v[1], 0.0, 1e-12);
  }
}

// Random sets whose sizes are not multiples of the vector width: the vector version equals the
// scalar reference to round-off, and the influence coefficients times Gamma equal the velocity.
TEST(BiotSavart, VectorMatchesScalarAndCoefficientsMatchVelocity) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-2.0, 2.0), pos(0.01, 0.1);
  for (const auto core : {VortexCore::scully, VortexCore::vatistas}) {
    for (std::size_t ns : {1u, 3u, 8u, 37u, 200u}) {
      Segs s;
      for (std::size_t j = 0; j < ns; ++j)
        s.add({u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}, u(rng), pos(rng));
      Pts p;
      for (int i = 0; i < 13; ++i) p.add({u(rng), u(rng), u(rng)});
      Vel a(13), b(13);
      induced_velocity_scalar(core, s.view(), p.view(), a.view());
      induced_velocity_simd(core, s.view(), p.view(), b.view());
      std::vector<double> cx(13 * ns), cy(13 * ns), cz(13 * ns), dx(13 * ns), dy(13 * ns), dz(13 * ns);
      influence_coefficients_scalar(core, s.view(), p.view(), cx.data(), cy.data(), cz.data());
      influence_coefficients_simd(core, s.view(), p.view(), dx.data(), dy.data(), dz.data());
      for (int i = 0; i < 13; ++i) {
        const double scale = std::abs(a.u[i]) + std::abs(a.v[i]) + std::abs(a.w[i]) + 1e-300;
        EXPECT_NEAR(a.u[i], b.u[i], 1e-12 * scale);
        EXPECT_NEAR(a.v[i], b.v[i], 1e-12 * scale);
        EXPECT_NEAR(a.w[i], b.w[i], 1e-12 * scale);
        double su = 0, sv = 0, sw = 0;
        for (std::size_t j = 0; j < ns; ++j) {
          const std::size_t o = i * ns + j;
          // Round-off relative to the coefficient vector. A segment short against its distance d
          // gets its coefficient from cos(theta_1) - cos(theta_2), a difference of nearly equal
          // numbers that amplifies the round-off by up to ~d / L (~100 for these random segments and
          // points); the vector kernel (AVX2 or AVX-512) and the scalar loop group the terms
          // differently. Measured up to 7e-13 of the vector (AVX-512 against the clang -O1 build).
          const double size = std::abs(cx[o]) + std::abs(cy[o]) + std::abs(cz[o]) + 1e-300;
          EXPECT_NEAR(cx[o], dx[o], 1e-11 * size);
          EXPECT_NEAR(cy[o], dy[o], 1e-11 * size);
          EXPECT_NEAR(cz[o], dz[o], 1e-11 * size);
          su += s.g[j] * cx[o], sv += s.g[j] * cy[o], sw += s.g[j] * cz[o];
        }
        EXPECT_NEAR(su, a.u[i], 1e-12 * scale);
        EXPECT_NEAR(sv, a.v[i], 1e-12 * scale);
        EXPECT_NEAR(sw, a.w[i], 1e-12 * scale);
      }
    }
  }
}

}  // namespace
