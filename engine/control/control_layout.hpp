#pragma once
// The shapes HHC works with (DESIGN §4, seed 5.19-5.20 and 5.24): the 12-vector z of 4/rev hub loads
//   Fx4c Fx4s Fy4c Fy4s Fz4c Fz4s Mx4c Mx4s My4c My4s Mz4c Mz4s
// and the 8-vector u of control harmonics
//   u2c u2s u3c u3s u4c u4s u5c u5s
// so T = dz/du (seed 5.2) is 12 x 8 (outputs by rows). The seed's §6.4 calls T "8 x 12"; its eq. 5.1
// z = T u fixes rows = outputs, which is what we use.
//
// The algorithms in engine/control/ take dynamic Eigen sizes: the same code serves the 12 x 8 rotor
// problem and the small problems the tests check against closed forms. Every input is size-checked.
#include <array>
#include <string_view>

namespace rs::control {

inline constexpr int kHubOutputs = 12;
inline constexpr int kControlInputs = 8;

inline constexpr std::array<std::string_view, kHubOutputs> kHubOutputNames = {
    "Fx4c", "Fx4s", "Fy4c", "Fy4s", "Fz4c", "Fz4s", "Mx4c", "Mx4s", "My4c", "My4s", "Mz4c", "Mz4s"};
inline constexpr std::array<std::string_view, kControlInputs> kControlInputNames = {
    "u2c", "u2s", "u3c", "u3s", "u4c", "u4s", "u5c", "u5s"};
// Hub-load components (pairs of z) and control harmonics (pairs of u), in the order of z and u.
inline constexpr std::array<std::string_view, kHubOutputs / 2> kHubComponentNames = {"Fx", "Fy", "Fz",
                                                                                     "Mx", "My", "Mz"};
inline constexpr std::array<int, kControlInputs / 2> kControlHarmonics = {2, 3, 4, 5};

}  // namespace rs::control
