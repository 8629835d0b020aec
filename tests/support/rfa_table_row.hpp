// One node of an RFA table (docs/rfa_table.md) as a CSV row, at full precision: what the tests write to
// turn a generated coefficient set into a table.
#pragma once

#include <ostream>

#include "engine/aero/rfa_coeffs.hpp"

namespace rs::test {

inline void write_rfa_row(std::ostream& os, double mach, double alpha_deg, const rs::aero::RfaCoeffs& c) {
  os.precision(17);
  os << mach << ',' << alpha_deg;
  for (int n = 0; n < c.n_lags; ++n) os << ',' << c.gamma[n];
  auto blk = [&](const rs::aero::Gain& g) {
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 2; ++k) os << ',' << g(j, k);
  };
  blk(c.C0);
  blk(c.C1);
  for (int n = 0; n < c.n_lags; ++n) blk(c.E[n]);
  os << '\n';
}

}  // namespace rs::test
