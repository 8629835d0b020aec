#pragma once
// The state of the momentum-theory models (uniform, linear): one number, the thrust coefficient the
// inflow is built from. Before the first revolution it is C_W; each revolution implies its own mean C_T.
#include "engine/inflow/inflow.hpp"

namespace rs::inflow {

class ThrustStateInflow : public Inflow {
 public:
  int state_size() const final { return 1; }
  void initial_state(double CW, double* state) const final { state[0] = CW; }
  void state_from(const RevolutionRecord& record, double* state) const final { state[0] = record.CT; }
};

}  // namespace rs::inflow
