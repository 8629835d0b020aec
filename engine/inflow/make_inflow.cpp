#include <stdexcept>

#include "engine/inflow/free_wake.hpp"
#include "engine/inflow/inflow.hpp"
#include "engine/inflow/linear_inflow.hpp"
#include "engine/inflow/uniform_inflow.hpp"

namespace rs::inflow {

std::unique_ptr<Inflow> make_inflow(::rs::InflowModel kind, const WakeSetup* wake) {
  switch (kind) {
    case ::rs::InflowModel::uniform:
      return std::make_unique<UniformInflow>();
    case ::rs::InflowModel::linear:
      return std::make_unique<LinearInflow>();
    case ::rs::InflowModel::free_wake:
      if (!wake) throw std::invalid_argument("make_inflow: the free wake needs a WakeSetup");
      return std::make_unique<FreeWakeInflow>(*wake);
  }
  throw std::invalid_argument("make_inflow: unknown inflow model");
}

}  // namespace rs::inflow
