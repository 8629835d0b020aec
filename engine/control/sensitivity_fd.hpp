#pragma once
// The sensitivity matrix T = dz/du (seed 5.2, §6.4) by finite differences about a base control u0, from
// a response z(u) (in the engine: a periodic, trimmed case per control).
//   forward:  T_j = (z(u0 + h_j e_j) - z(u0)) / h_j                          error  h_j/2 d2z/du_j2 + ...
//   central:  T_j = (z(u0 + h_j e_j) - z(u0 - h_j e_j)) / (2 h_j)            error  h_j^2/6 d3z/du_j3 + ...
// so central differences are exact (to round-off) for a response quadratic in u.
//
// Linearity diagnostic, per input column j: the relative difference of two estimates of the column,
//   central: |D_fwd - D_cen| / |D_cen| = |z+ - 2 z0 + z-| / |z+ - z-|   (z0 is run anyway);
//   forward: |D_h - D_{h/2}| / |D_h|, from one extra run at u0 + h_j/2 e_j (linearity_check).
// It is ~ h |d2z/du2| / (2 |dz/du|): 0 for a linear response, large where a step of h is not "small".
// (0 when both estimates vanish.)
//
// For the task graph the runs are independent: fd_points lists the controls, fd_assemble builds T from the
// responses in the same order; fd_sensitivity does both with a callback.
#include <Eigen/Core>
#include <functional>
#include <vector>

namespace rs::control {

enum class FdStencil { Forward, Central };

struct FdOptions {
  FdStencil stencil = FdStencil::Central;
  // Step per input (size nu), or one value for all (size 1), > 0. The default 0.1 is for AFC's u in
  // [-1, 1]; steps near 0.01 would fall under the jets-off threshold of 1 % (seed §5.4).
  Eigen::VectorXd steps = Eigen::VectorXd::Constant(1, 0.1);
  bool linearity_check = true;  // forward only: run the half steps too (central has it for free)
};

struct FdSensitivity {
  Eigen::MatrixXd T;   // nz x nu
  Eigen::VectorXd z0;  // z(u0)
  Eigen::VectorXd u0;
  Eigen::VectorXd steps;  // per input, as used
  FdStencil stencil = FdStencil::Central;
  Eigen::VectorXd linearity;  // per input; empty for forward without linearity_check
  int evaluations = 0;
};

// The controls to run: [0] = u0, then per input j: central u0 + h_j e_j, u0 - h_j e_j; forward
// u0 + h_j e_j (and u0 + h_j/2 e_j with linearity_check). Throws std::invalid_argument on bad steps.
std::vector<Eigen::VectorXd> fd_points(const Eigen::VectorXd& u0, const FdOptions& opt = {});

// z[i] is the response at fd_points(u0, opt)[i]. Throws on a count or size mismatch or non-finite z.
FdSensitivity fd_assemble(const Eigen::VectorXd& u0, const FdOptions& opt,
                          const std::vector<Eigen::VectorXd>& z);

FdSensitivity fd_sensitivity(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& z_of_u,
                             const Eigen::VectorXd& u0, const FdOptions& opt = {});

// The determinants of the 2 x 2 blocks of T (seed 6.6-6.7, Fig. 6.11): block (h, c) relates the cos/sin
// inputs of harmonic h (columns 2h, 2h+1) to the cos/sin outputs of hub-load component c (rows 2c, 2c+1):
//   T_{N,c} = [ dz_c,c/du_N,c  dz_c,s/du_N,c ;  dz_c,c/du_N,s  dz_c,s/du_N,s ]        (6.7)
// which is the transpose of that block of T: the determinant is the same. Returns (nu/2) x (nz/2):
// rows = harmonics 2..5, columns = Fx Fy Fz Mx My Mz for the rotor's 12 x 8 T (the layout of 6.6).
// Throws for odd dimensions.
Eigen::MatrixXd block_determinants(const Eigen::MatrixXd& T);

}  // namespace rs::control
