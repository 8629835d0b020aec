#include "engine/dynamics/coupled_rhs.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/dynamics/blade_kinematics.hpp"

namespace rs::dynamics {
namespace {

using MassMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxModal, kMaxModal>;

// Geometric pitch theta_G(x, psi) (seed 4.5): collective at 0.75 R, linear twist, 1/rev cyclic.
struct Pitch {
  double value, rate, accel;  // d/dpsi and d2/dpsi2 of the cyclic part
};

// cs, sn: cos and sin of the azimuth.
Pitch pitch(const RotorModel& m, const Controls& c, double x, double cs, double sn) {
  const double r = m.e + x;
  return {c.theta0 + m.twist / m.length * (r - 0.75) + c.theta1c * cs + c.theta1s * sn,
          -c.theta1c * sn + c.theta1s * cs, -c.theta1c * cs - c.theta1s * sn};
}

}  // namespace

CoupledRhs::CoupledRhs(const RotorModel& model, const inflow::Inflow& inflow) : m_(model), inflow_(inflow) {
  const int na = m_.aero.n;
  qdd_.assign(m_.nq, 0.0);
  gen_.assign(m_.nq, 0.0);
  for (auto* v :
       {&U_,    &mach_, &alpha_, &W0_,   &W1_,  &W0d_, &W1d_, &W0f_, &W1f_, &rlm_, &cl_, &cm_,  &cd_,
        &dcl0_, &dcl1_, &dcm0_,  &dcm1_, &p5y_, &p5z_, &mx_,  &dy_,  &dz_,  &v1_,  &w1_, &clnc_})
    v->assign(na, 0.0);
  a_.assign(static_cast<std::size_t>(na) * m_.nq, 0.0);
  point_loads_.assign(7 * static_cast<std::size_t>(m_.structure.n), 0.0);
  station_position_.assign(3 * static_cast<std::size_t>(na), 0.0);
  coeffs_.resize(na);
  linear_.resize(na);
  actuator_ = actuators::ActuatorEvaluator(m_.afc, m_.microflap);
  cq_.assign(static_cast<std::size_t>(na) * m_.nq, 0.0);
  if (m_.nq > kMaxModal) throw std::invalid_argument("too many modes: at most 24 modal coordinates");
  for (auto* v : {&snap_.alpha_eff, &snap_.mach, &snap_.cl, &snap_.cm, &snap_.cd, &snap_.ut, &snap_.up,
                  &snap_.u, &snap_.cl_circulatory})
    v->assign(na, 0.0);
  r_.resize(na);
  for (int i = 0; i < na; ++i) r_[i] = m_.e + m_.aero.x[i];
  for (auto* v : {&lam_i_, &lam_i_rate_, &ux_i_, &ux_i_rate_, &uy_i_, &uy_i_rate_}) v->assign(na, 0.0);
  induced_ = {lam_i_.data(),     lam_i_rate_.data(), ux_i_.data(),
              ux_i_rate_.data(), uy_i_.data(),       uy_i_rate_.data()};
}

int CoupledRhs::derivatives(double psi, const double* y, double* ydot) {
  for (int k = 0; k < m_.state_size(); ++k)
    if (!std::isfinite(y[k])) return 1;
  evaluate(psi, y, ydot, nullptr);
  return 0;
}

RootLoads CoupledRhs::root_loads(double psi, const double* y) {
  RootLoads loads{};
  evaluate(psi, y, nullptr, &loads);
  return loads;
}

void CoupledRhs::evaluate(double psi, const double* y, double* ydot, RootLoads* loads) {
  const int nq = m_.nq, nw = m_.nw, nv = m_.nv, np = m_.np;
  const double* q = y;
  const double* qd = y + nq;
  const double* xa = y + 2 * nq;
  const double c = m_.cos_precone, s = m_.sin_precone;
  const double cps = std::cos(psi), sps = std::sin(psi);
  const double g = m_.gravity;
  const double sa = std::sin(controls_.alpha_R), ca = std::cos(controls_.alpha_R);
  const double sr = std::sin(controls_.phi_R), cr = std::cos(controls_.phi_R);
  // Gravity per unit mass: frame "1" is pitched by alpha_R and rolled by phi_R from the level frame
  // (seed B.1 with the roll of the trim), then to the rotating "2" frame (B.2; B.60-B.62 at phi_R = 0).
  const double g1x = -g * sa, g1y = -g * ca * sr, gz = -g * ca * cr;
  const double gx = g1x * cps + g1y * sps, gy = -g1x * sps + g1y * cps;
  std::fill(gen_.begin(), gen_.end(), 0.0);

  // ---- Structure: inertial (without the modal accelerations), gravitational and elastic loads at the
  // Gauss points, projected on the modes by virtual work (seed C.8-C.10, B.34-B.35, B.58). The modes
  // are orthonormal in the blade's mass (int m W_j W_k = delta_jk), so the modal accelerations' part
  // is the diagonal generalized mass below whatever the mass distribution.
  const ModeTable& st = m_.structure;
  const int ns = st.n;
  auto structural_point = [&](int i, ElasticAxisState<double>& e, double p2[3], double& qx, double theta1,
                              const Pitch& th) {
    // u'' (without the q'' part) = -(qd' Cw qd + qd' Cv qd): second-order, kept for consistency.
    double udd = 0.0;
    for (int j = 0; j < nw; ++j)
      for (int k = 0; k < nw; ++k) udd -= st.Cw[(j * nw + k) * ns + i] * qd[j] * qd[k];
    for (int j = 0; j < nv; ++j)
      for (int k = 0; k < nv; ++k) udd -= st.Cv[(j * nv + k) * ns + i] * qd[nw + j] * qd[nw + k];
    // a = r'' + 2 e_z x r' + e_z x (e_z x R) (B.27 with Omega = 1), r'' without modal accelerations.
    const double ax = c * udd - 2.0 * e.rdot[1] - e.R[0];
    const double ay = 2.0 * e.rdot[0] - e.R[1];
    const double az = s * udd;
    p2[0] = -ax + gx;
    p2[1] = -ay + gy;
    p2[2] = -az + gz;
    // Torsional inertia and the propeller moment of the thin section about the elastic axis.
    qx = -m_.km_sq * th.accel - m_.propeller_sq * 0.5 * std::sin(2.0 * theta1);
  };

  for (int i = 0; i < ns; ++i) {
    ElasticAxisState<double> e;
    elastic_axis_state(m_, st, i, q, qd, e);
    const Pitch th = pitch(m_, controls_, st.x[i], cps, sps);
    const double theta1 = th.value + e.phi;
    double p2[3], qx;
    structural_point(i, e, p2, qx, theta1, th);
    // Per unit length: the point's mass per length (blade.mass_table; 1 for a uniform blade).
    const double mi = m_.mass_at[i];
    p2[0] *= mi, p2[1] *= mi, p2[2] *= mi, qx *= mi;
    if (loads) {  // for the force summation
      double* kept = &point_loads_[7 * static_cast<std::size_t>(i)];
      kept[0] = p2[0], kept[1] = p2[1], kept[2] = p2[2], kept[3] = qx;
      kept[4] = e.R[0], kept[5] = e.R[1], kept[6] = e.R[2];
    }
    const double p3x = c * p2[0] + s * p2[2], p3y = p2[1], p3z = -s * p2[0] + c * p2[2];
    double w2 = 0.0, v2 = 0.0, phi1 = 0.0;
    for (int j = 0; j < nw; ++j) w2 += st.W2[j * ns + i] * q[j];
    for (int j = 0; j < nv; ++j) v2 += st.V2[j * ns + i] * q[nw + j];
    for (int j = 0; j < np; ++j) phi1 += st.P1[j * ns + i] * q[nw + nv + j];
    // Bending curvatures in the principal axes of the pitched section.
    const double ct = std::cos(theta1), stt = std::sin(theta1);
    const double kf = w2 * ct - v2 * stt, kl = v2 * ct + w2 * stt;
    const double EIf = m_.flap_stiffness_at[i], EIl = m_.lag_stiffness_at[i], GJ = m_.torsion_stiffness_at[i];
    const double wt = st.weight[i];
    for (int j = 0; j < nw; ++j) {
      double cq = 0.0;  // (Cw q)_j: -d u / d q_wj
      for (int k = 0; k < nw; ++k) cq += st.Cw[(j * nw + k) * ns + i] * q[k];
      gen_[j] +=
          wt * (p3z * st.W[j * ns + i] - p3x * cq - (EIf * kf * ct + EIl * kl * stt) * st.W2[j * ns + i]);
    }
    for (int j = 0; j < nv; ++j) {
      double cq = 0.0;
      for (int k = 0; k < nv; ++k) cq += st.Cv[(j * nv + k) * ns + i] * q[nw + k];
      gen_[nw + j] +=
          wt * (p3y * st.V[j * ns + i] - p3x * cq - (-EIf * kf * stt + EIl * kl * ct) * st.V2[j * ns + i]);
    }
    for (int j = 0; j < np; ++j)
      gen_[nw + nv + j] += wt * (qx * st.P[j * ns + i] - GJ * phi1 * st.P1[j * ns + i] -
                                 (EIl - EIf) * kf * kl * st.P[j * ns + i]);
  }

  // ---- Aerodynamics at the stations (seed 4.36-4.60), section states from the SoA vector xa.
  // One dual-number pass per station gives the values and the time derivatives of the generalized
  // motions along the trajectory without the modal accelerations; the part linear in the modal
  // accelerations (a_k = dW0dot/dqdd_k = dW0/dqd_k, W0 being linear in the rates) is analytic, so the
  // apparent-mass terms of the RFA (C1, seed 4.12) go into the generalized mass matrix (C.22-C.24).
  const ModeTable& at = m_.aero;
  const int na = at.n;
  const double mu = controls_.mu;
  // Free stream V along +x0 in frame "1" (mu = V cos alpha_R / Omega R, seed 4.42): its parts along
  // y1 and through the disk carry the roll too.
  const double vfree = mu / std::cos(controls_.alpha_R);
  const double mu_y = -vfree * sa * sr;
  const double lam_free = vfree * sa * cr;
  const double b = m_.semichord;
  const double umin = m_.min_section_speed;
  const bool reverse = m_.config.aero.reverse_flow;
  Dual qD[kMaxModal], qdD[kMaxModal];
  for (int j = 0; j < nq; ++j) {
    qD[j] = Dual(q[j], qd[j]);
    qdD[j] = Dual(qd[j], 0.0);
  }
  // cos and sin of Dual(psi, 1): their derivatives are -sin and cos.
  const Dual cos_psi(cps, -sps), sin_psi(sps, cps);
  // The induced velocity at every station at once, with its exact azimuth rate (inflow.hpp).
  inflow_.induced(psi, r_, induced_);
  const bool inplane = inflow_.has_inplane();
  for (int i = 0; i < na; ++i) {
    ElasticAxisState<Dual> e;
    elastic_axis_state(m_, at, i, qD, qdD, e);
    const Dual lam(lam_free + lam_i_[i], lam_i_rate_[i]);
    SectionVelocity<Dual> sv;
    if (inplane)
      section_velocity(m_, e, cos_psi, sin_psi, Dual(mu + ux_i_[i], ux_i_rate_[i]),
                       Dual(mu_y + uy_i_[i], uy_i_rate_[i]), lam, sv);
    else
      section_velocity(m_, e, cos_psi, sin_psi, Dual(mu, 0.0), Dual(mu_y, 0.0), lam, sv);
    const Pitch th = pitch(m_, controls_, at.x[i], cps, sps);
    const Dual alpha = Dual(th.value, th.rate) + e.phi;
    // U = U_T (seed 4.6), made positive and smooth through the reverse-flow boundary U_T = 0: a kink
    // there (|U_T| or a hard floor) costs the integrator step rejections at every crossing.
    const Dual U = sqrt(sv.UT * sv.UT + umin * umin);
    const Dual W0 = U * alpha - sv.UP;  // seed 4.3 with -hdot = U_P (4.6-4.7)
    U_[i] = U.v;
    // Likewise a smooth Mach floor instead of the section model's clamp (coefficients are then
    // evaluated above M = 0.05 only, in the low-speed region where the airloads are negligible).
    mach_[i] = std::hypot(U.v * m_.tip_mach, m_.min_section_mach);
    alpha_[i] = alpha.v - std::atan2(sv.UP.v, U.v);
    W0_[i] = W0.v;
    W1_[i] = b * (th.rate + e.phid.v);
    W0f_[i] = W0.d;
    W1f_[i] = b * th.accel;
    // Seed 4.35: no lift or moment where U_T < 0, blended over |U_T| ~ umin so the right-hand side
    // stays smooth (the airloads there scale with umin^2 and the blend changes nothing else).
    rlm_[i] = reverse ? 0.5 * (1.0 + std::tanh(sv.UT.v / umin)) : 1.0;
    snap_.ut[i] = sv.UT.v;
    snap_.up[i] = sv.UP.v;
    v1_[i] = e.v1.v;
    w1_[i] = e.w1.v;
    if (loads)
      for (int k = 0; k < 3; ++k) station_position_[3 * static_cast<std::size_t>(i) + k] = e.R[k].v;
    // d(u', v', w')/d(qd_k) in the "3" frame and the resulting d(U_T, U_P)/d(qd_k).
    double* ak = &a_[static_cast<std::size_t>(i) * nq];
    double* cq = &cq_[static_cast<std::size_t>(i) * nq];
    for (int j = 0; j < nw; ++j) {
      double c = 0.0;
      for (int k = 0; k < nw; ++k) c += at.Cw[(j * nw + k) * na + i] * q[k];
      cq[j] = c;
    }
    for (int j = 0; j < nv; ++j) {
      double c = 0.0;
      for (int k = 0; k < nv; ++k) c += at.Cv[(j * nv + k) * na + i] * q[nw + k];
      cq[nw + j] = c;
    }
    const double v1 = e.v1.v, w1 = e.w1.v;
    for (int k = 0; k < nq; ++k) {
      double dx = 0.0, dy = 0.0, dz = 0.0;
      if (k < nw) {
        dx = -cq[k];
        dz = at.W[k * na + i];
      } else if (k < nw + nv) {
        dx = -cq[k];
        dy = at.V[(k - nw) * na + i];
      }
      const double dUT = -v1 * dx + dy - v1 * w1 * dz, dUP = -w1 * dx + dz;
      const double dU = sv.UT.v / U.v * dUT;
      ak[k] = alpha.v * dU - dUP;
    }
  }
  for (int i = 0; i < na; ++i)
    aero::rfa_coefficients(m_.section, mach_[i], alpha_[i], coeffs_[i], &linear_[i]);
  aero::SectionInputs in{U_.data(),      mach_.data(),
                         alpha_.data(),  W0_.data(),
                         W1_.data(),     W0f_.data(),
                         W1f_.data(),    rlm_.data(),
                         coeffs_.data(), m_.section.airfoil ? linear_.data() : nullptr};
  aero::SectionOutputs out{cl_.data(),   cm_.data(),   cd_.data(),  dcl0_.data(),
                           dcl1_.data(), dcm0_.data(), dcm1_.data()};
  aero::section_outputs(m_.section, xa, in, out);
  // The actuator, jet ROM (seed 3.10-3.11) or microflap lag (seed 5.3): its increments do not depend
  // on the accelerations, so they are part of the loads on both passes; its derivatives are computed
  // here, once.
  const double* xfc = y + m_.actuator_offset();
  actuator_.evaluate(psi, U_.data(), mach_.data(), alpha_.data(), xfc,
                     ydot ? ydot + m_.actuator_offset() : nullptr);
  actuator_.add_increments(rlm_.data(), cl_.data(), cm_.data(), cd_.data());

  // Generalized mass: structural (diagonal, orthonormal modes) plus the apparent mass.
  MassMatrix M = MassMatrix::Zero(nq, nq);
  for (int j = 0; j < nq; ++j) M(j, j) = m_.mass[j];
  double gl[kMaxModal], gm[kMaxModal];
  for (int i = 0; i < na; ++i) {
    const double ut = snap_.ut[i], up = snap_.up[i];
    const double U = U_[i];
    const double qdyn = m_.rho * U * U * b;            // rho U^2 b (4.36, 4.38)
    const double qmom = 2.0 * m_.rho * U * U * b * b;  // 4.37
    const double vmag = std::sqrt(ut * ut + up * up + umin * umin);
    const double dy = -ut / vmag, dz = -up / vmag;  // direction of the air velocity (y5, z5)
    dy_[i] = dy;
    dz_[i] = dz;
    // Lift normal and drag parallel to the air velocity in the section plane (Fig. 4.7, 4.50).
    const double L = qdyn * cl_[i], D = qdyn * cd_[i], Ma = qmom * cm_[i];
    const double py5 = D * dy + L * dz, pz5 = D * dz - L * dy;
    const double v1 = v1_[i], w1 = w1_[i];
    const double* cq = &cq_[static_cast<std::size_t>(i) * nq];
    const double wt = at.weight[i];
    // "5" -> "3" with the transpose of B.6, projected on the modes by virtual work.
    auto project = [&](double fy5, double fz5, double mx, double* g) {
      const double p3x = -v1 * fy5 - w1 * fz5, p3y = fy5, p3z = -v1 * w1 * fy5 + fz5;
      for (int j = 0; j < nw; ++j) g[j] = wt * (p3z * at.W[j * na + i] - p3x * cq[j]);
      for (int j = 0; j < nv; ++j) g[nw + j] = wt * (p3y * at.V[j * na + i] - p3x * cq[nw + j]);
      for (int j = 0; j < np; ++j) g[nw + nv + j] = wt * mx * at.P[j * na + i];
    };
    double gi[kMaxModal];
    project(py5, pz5, Ma, gi);
    for (int j = 0; j < nq; ++j) gen_[j] += gi[j];
    if (dcl0_[i] != 0.0 || dcl1_[i] != 0.0 || dcm0_[i] != 0.0 || dcm1_[i] != 0.0) {
      project(qdyn * dz, -qdyn * dy, 0.0, gl);  // per unit C_l
      project(0.0, 0.0, qmom, gm);              // per unit C_m
      const double* ak = &a_[static_cast<std::size_t>(i) * nq];
      for (int k = 0; k < nq; ++k) {
        const double pk = k >= nw + nv ? b * at.P[(k - nw - nv) * na + i] : 0.0;  // dW1dot/dqdd_k
        const double scl = dcl0_[i] * ak[k] + dcl1_[i] * pk, scm = dcm0_[i] * ak[k] + dcm1_[i] * pk;
        for (int j = 0; j < nq; ++j) M(j, k) -= gl[j] * scl + gm[j] * scm;
      }
    }
  }

  // ---- Modal accelerations (seed C.24).
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxModal, 1> rhs(nq);
  for (int j = 0; j < nq; ++j) rhs[j] = gen_[j] - m_.damping[j] * qd[j];
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxModal, 1> sol =
      Eigen::PartialPivLU<MassMatrix>(M).solve(rhs);
  for (int j = 0; j < nq; ++j) qdd_[j] = sol[j];

  // The generalized motions' rates with the accelerations, and the section loads that go with them.
  for (int i = 0; i < na; ++i) {
    const double* ak = &a_[static_cast<std::size_t>(i) * nq];
    double w0 = W0f_[i], w1d = W1f_[i];
    for (int k = 0; k < nq; ++k) w0 += ak[k] * qdd_[k];
    for (int j = 0; j < np; ++j) w1d += b * at.P[j * na + i] * qdd_[nw + nv + j];
    W0d_[i] = w0;
    W1d_[i] = w1d;
  }
  aero::SectionInputs in_full{U_.data(),      mach_.data(),
                              alpha_.data(),  W0_.data(),
                              W1_.data(),     W0d_.data(),
                              W1d_.data(),    rlm_.data(),
                              coeffs_.data(), m_.section.airfoil ? linear_.data() : nullptr};
  if (loads) {
    aero::SectionOutputs out_full{cl_.data(), cm_.data(), cd_.data()};
    out_full.cl_noncirculatory = clnc_.data();
    aero::section_outputs(m_.section, xa, in_full, out_full);
    actuator_.add_increments(rlm_.data(), cl_.data(), cm_.data(), cd_.data());
    // The jets' and the flap's increments change the circulation: they stay in it.
    for (int i = 0; i < na; ++i) snap_.cl_circulatory[i] = cl_[i] - clnc_[i];
  }
  for (int i = 0; i < na; ++i) {
    const double U = U_[i];
    const double qdyn = m_.rho * U * U * b;
    const double L = qdyn * cl_[i], D = qdyn * cd_[i];
    p5y_[i] = D * dy_[i] + L * dz_[i];
    p5z_[i] = D * dz_[i] - L * dy_[i];
    mx_[i] = 2.0 * m_.rho * U * U * b * b * cm_[i];
    snap_.alpha_eff[i] = alpha_[i];
    snap_.mach[i] = mach_[i];
    snap_.cl[i] = cl_[i];
    snap_.cm[i] = cm_[i];
    snap_.cd[i] = cd_[i];
    snap_.u[i] = U;
  }

  if (ydot) {
    for (int j = 0; j < nq; ++j) {
      ydot[j] = qd[j];
      ydot[nq + j] = qdd_[j];
    }
    aero::section_derivatives(m_.section, xa, in_full, ydot + 2 * nq);
  }

  if (loads) {
    // Force summation (C.38-C.39): the distributed loads, now with the modal accelerations, integrated
    // over the span; moments about the hub centre in the "2" frame.
    RootLoads& L = *loads;
    L.fill(0.0);
    // The loads without the modal accelerations and the positions are the first pass's (the values of
    // a Dual are the same arithmetic as the double computation).
    for (int i = 0; i < ns; ++i) {
      const double* kept = &point_loads_[7 * static_cast<std::size_t>(i)];
      double p2[3] = {kept[0], kept[1], kept[2]}, qx = kept[3];
      const double R[3] = {kept[4], kept[5], kept[6]};
      double wdd = 0.0, vdd = 0.0, phidd = 0.0;
      for (int j = 0; j < nw; ++j) wdd += st.W[j * ns + i] * qdd_[j];
      for (int j = 0; j < nv; ++j) vdd += st.V[j * ns + i] * qdd_[nw + j];
      for (int j = 0; j < np; ++j) phidd += st.P[j * ns + i] * qdd_[nw + nv + j];
      const double mi = m_.mass_at[i];
      p2[0] -= mi * (-s * wdd);
      p2[1] -= mi * vdd;
      p2[2] -= mi * (c * wdd);
      qx -= mi * m_.km_sq * phidd;
      const double wt = st.weight[i];
      for (int k = 0; k < 3; ++k) L[k] += wt * p2[k];
      L[3] += wt * (R[1] * p2[2] - R[2] * p2[1] + qx * c);
      L[4] += wt * (R[2] * p2[0] - R[0] * p2[2]);
      L[5] += wt * (R[0] * p2[1] - R[1] * p2[0] + qx * s);
    }
    for (int i = 0; i < na; ++i) {
      const double* R = &station_position_[3 * static_cast<std::size_t>(i)];
      const double v1 = v1_[i], w1 = w1_[i];
      const double py5 = p5y_[i], pz5 = p5z_[i];
      const double p3x = -v1 * py5 - w1 * pz5, p3y = py5, p3z = -v1 * w1 * py5 + pz5;
      const double p2x = c * p3x - s * p3z, p2y = p3y, p2z = s * p3x + c * p3z;
      // Pitching moment about x5 = x3 + v' y3 + w' z3.
      const double m3x = mx_[i], m3y = mx_[i] * v1, m3z = mx_[i] * w1;
      const double m2x = c * m3x - s * m3z, m2y = m3y, m2z = s * m3x + c * m3z;
      const double wt = at.weight[i];
      L[0] += wt * p2x;
      L[1] += wt * p2y;
      L[2] += wt * p2z;
      L[3] += wt * (R[1] * p2z - R[2] * p2y + m2x);
      L[4] += wt * (R[2] * p2x - R[0] * p2z + m2y);
      L[5] += wt * (R[0] * p2y - R[1] * p2x + m2z);
    }
  }
}

void CoupledRhs::initial_state(double psi, double* y) {
  std::fill(y, y + m_.state_size(), 0.0);
  // Evaluate the section inputs for the undeformed blade, then the quasi-steady section states.
  evaluate(psi, y, nullptr, nullptr);
  aero::SectionInputs in{U_.data(),  mach_.data(), alpha_.data(), W0_.data(),
                         W1_.data(), W0d_.data(),  W1d_.data(),   rlm_.data()};
  aero::section_initial_state(m_.section, in, y + 2 * m_.nq);
  actuator_.initial_state(psi, U_.data(), mach_.data(), alpha_.data(), y + m_.actuator_offset());
}

}  // namespace rs::dynamics
