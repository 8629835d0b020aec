#pragma once
// The configured inflow model of a rotor (inflow.model), with what a free wake needs of the rotor.
#include <memory>

#include "engine/dynamics/rotor_model.hpp"
#include "engine/inflow/inflow.hpp"
#include "engine/inflow/wake_setup.hpp"

namespace rs::dynamics {

inflow::WakeSetup wake_setup(const RotorModel& m);
std::unique_ptr<inflow::Inflow> make_rotor_inflow(const RotorModel& m);

}  // namespace rs::dynamics
