#pragma once
// Hub loads from the root loads of one reference blade (seed C.38-C.44). Identical blades in periodic
// steady state: blade k at time psi carries the reference blade's load at azimuth
// psi_k = psi + 2 pi (k-1)/N_b (C.40), rotated from its "2" frame into the nonrotating "1" frame by
// psi_k (B.2) and summed.
#include <Eigen/Core>
#include <array>
#include <limits>
#include <vector>

namespace rs::hub {

// Root loads of the reference blade in its rotating frame "2", sampled at n equally spaced azimuths
// psi_j = psi[0] + 2 pi j / n over one period. Components: Fx2 Fy2 Fz2 Mx2 My2 Mz2.
struct RootLoadHistory {
  int n = 0;
  std::vector<double> psi;
  std::array<std::vector<double>, 6> frame2;
};

// Not a number until sum_blades() fills it: a periodic solve that fails reports no loads (JSON null),
// not zeros or whatever the memory held.
struct HubLoads {
  std::array<std::vector<double>, 6> frame1;  // summed hub loads Fx Fy Fz Mx My Mz vs psi, frame "1"
  Eigen::Matrix<double, 6, 1> mean =          // Fx Fy Fz Mx My Mz
      Eigen::Matrix<double, 6, 1>::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Matrix<double, 12, 1> harmonics =  // N_b/rev: Fx c s, Fy c s, Fz c s, Mx c s, My c s, Mz c s
      Eigen::Matrix<double, 12, 1>::Constant(std::numeric_limits<double>::quiet_NaN());
  double vibration_objective =  // J = z' Q z over `harmonics` (DESIGN §4); sqrt(J) on request
      std::numeric_limits<double>::quiet_NaN();
};

// Throws std::invalid_argument when blades < 1, sizes disagree with n, psi is not equally spaced over one
// period, n is not a multiple of N_b (the phase shift must land on a sample), or n <= 2 N_b (the N_b/rev
// harmonic would alias). Q = nullptr means Q = I.
HubLoads sum_blades(const RootLoadHistory& history, int blades,
                    const Eigen::Matrix<double, 12, 12>* Q = nullptr);

}  // namespace rs::hub
