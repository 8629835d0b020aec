#pragma once
// Kinematics of a point on the elastic axis of the deformed blade and the air velocity it sees,
// built from the modal sums (seed C.1-C.3, B.22, B.26) instead of symbolic expansion. Templated on the
// scalar so the same code gives values (double) and exact time derivatives (Dual).
#include <cmath>

#include "engine/dynamics/dual.hpp"
#include "engine/dynamics/rotor_model.hpp"

namespace rs::dynamics {

template <class T>
struct ElasticAxisState {
  T w, w1, v, v1, phi;  // displacements, slopes, elastic twist
  T wd, vd, phid;       // their rates
  T u, ud;              // axial foreshortening and its rate
  T R[3];               // position in the rotating "2" frame (hub centre origin)
  T rdot[3];            // velocity relative to the rotating frame, "2" components
};

// Modal sums at point i of table t. q and qd are the modal coordinates and rates (flap, lag, torsion).
template <class T>
inline void elastic_axis_state(const RotorModel& m, const ModeTable& t, int i, const T* q, const T* qd,
                               ElasticAxisState<T>& s) {
  const int n = t.n;
  const T* qw = q;
  const T* qv = q + m.nw;
  const T* qp = q + m.nw + m.nv;
  const T* qwd = qd;
  const T* qvd = qd + m.nw;
  const T* qpd = qd + m.nw + m.nv;
  s.w = s.w1 = s.v = s.v1 = s.phi = s.wd = s.vd = s.phid = s.u = s.ud = T(0.0);
  for (int j = 0; j < m.nw; ++j) {
    s.w += t.W[j * n + i] * qw[j];
    s.w1 += t.W1[j * n + i] * qw[j];
    s.wd += t.W[j * n + i] * qwd[j];
    for (int k = 0; k < m.nw; ++k) {
      const double c = t.Cw[(j * m.nw + k) * n + i];
      s.u -= 0.5 * c * qw[j] * qw[k];
      s.ud -= c * qwd[j] * qw[k];
    }
  }
  for (int j = 0; j < m.nv; ++j) {
    s.v += t.V[j * n + i] * qv[j];
    s.v1 += t.V1[j * n + i] * qv[j];
    s.vd += t.V[j * n + i] * qvd[j];
    for (int k = 0; k < m.nv; ++k) {
      const double c = t.Cv[(j * m.nv + k) * n + i];
      s.u -= 0.5 * c * qv[j] * qv[k];
      s.ud -= c * qvd[j] * qv[k];
    }
  }
  for (int j = 0; j < m.np; ++j) {
    s.phi += t.P[j * n + i] * qp[j];
    s.phid += t.P[j * n + i] * qpd[j];
  }
  // "3" frame is preconed by beta_p about y2 (seed B.3, here with exact trigonometry).
  const double c = m.cos_precone, sn = m.sin_precone;
  const T xu = t.x[i] + s.u;
  s.R[0] = m.e + c * xu - sn * s.w;
  s.R[1] = s.v;
  s.R[2] = sn * xu + c * s.w;
  s.rdot[0] = c * s.ud - sn * s.wd;
  s.rdot[1] = s.vd;
  s.rdot[2] = sn * s.ud + c * s.wd;
}

template <class T>
struct SectionVelocity {
  T UT, UP, UR;  // air velocity components along -y5, -z5, +x5 (seed 4.39-4.49, Fig. 4.7)
};

// Air velocity seen by the section: free stream and inflow (4.40) minus the blade velocity (4.41),
// rotated to the "5" frame through "3" (B.3, B.6). (mu_x, mu_y) is the in-plane free stream in the
// hub frame "1" (x aft, y starboard), lambda the total inflow, positive down through the disk.
// cos_psi and sin_psi are of the blade azimuth (the same for every station: computed once).
template <class T>
inline void section_velocity(const RotorModel& m, const ElasticAxisState<T>& s, T cos_psi, T sin_psi, T mu_x,
                             T mu_y, T lambda, SectionVelocity<T>& out) {
  // Inertial velocity of the elastic-axis point, "2" components: rdot + Omega e_z2 x R (B.26).
  const T vx = s.rdot[0] - s.R[1];
  const T vy = s.rdot[1] + s.R[0];
  const T vz = s.rdot[2];
  // Air velocity relative to the section, "2" components.
  const T ax = mu_x * cos_psi + mu_y * sin_psi - vx;
  const T ay = -mu_x * sin_psi + mu_y * cos_psi - vy;
  const T az = -lambda - vz;
  const double c = m.cos_precone, sn = m.sin_precone;
  const T a3x = c * ax + sn * az;
  const T a3y = ay;
  const T a3z = -sn * ax + c * az;
  out.UR = a3x + s.v1 * a3y + s.w1 * a3z;
  out.UT = -(-s.v1 * a3x + a3y - s.v1 * s.w1 * a3z);
  out.UP = -(-s.w1 * a3x + a3z);
}

}  // namespace rs::dynamics
