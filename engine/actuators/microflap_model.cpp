#include "engine/actuators/microflap_model.hpp"

#include <algorithm>
#include <string>

#include "engine/actuators/actuated_stations.hpp"
#include "engine/actuators/afc_signal.hpp"
#include "engine/config/config_error.hpp"

namespace rs::actuators {

double microflap_command(const ActuatorConfig& a, double psi) {
  const double dmax = a.microflap_max;
  return std::clamp(a.microflap_delta0 + 0.5 * dmax * afc_signal(a, psi), 0.0, dmax);
}

bool microflap_is_zero(const ActuatorConfig& a) {
  return a.kind != ActuatorKind::microflap || actuator_is_off(a);
}

MicroflapModel::MicroflapModel(const ActuatorConfig& cfg, const std::vector<double>& station_r,
                               double semichord, TableCache* tables)
    : cfg_(cfg), b_(semichord) {
  if (microflap_is_zero(cfg)) return;
  stations_ = actuated_stations(cfg, station_r);
  table_ = tables ? tables->microflap(cfg.microflap_table)
                  : std::make_shared<const MicroflapTable>(MicroflapTable::load(cfg.microflap_table));
}

MicroflapEvaluator::MicroflapEvaluator(const MicroflapModel& m) : m_(&m) {
  dc_.assign(3 * static_cast<std::size_t>(m.count()), 0.0);
}

void MicroflapEvaluator::evaluate(double psi, const double* U, const double* mach, const double* x,
                                  double* xdot) {
  if (!m_ || !m_->active()) return;
  const int n = m_->count();
  const ActuatorConfig& a = m_->config();
  const double xc = microflap_command(a, psi) / a.microflap_max;
  const double rate = 1.0 / (a.microflap_lag * m_->semichord());  // (ds/dpsi) / (U tau) = 1 / (b tau)
  for (int j = 0; j < n; ++j) {
    const int i = m_->stations()[j];
    const MicroflapIncrements full = m_->table().evaluate(mach[i]);
    dc_[j] = x[j] * full.dcl;
    dc_[n + j] = x[j] * full.dcm;
    dc_[2 * n + j] = x[j] * full.dcd;
    if (xdot) xdot[j] = U[i] * rate * (xc - x[j]);
  }
}

void MicroflapEvaluator::add_increments(const double* rlm, double* cl, double* cm, double* cd) const {
  if (!m_ || !m_->active()) return;
  const int n = m_->count();
  for (int j = 0; j < n; ++j) {
    const int i = m_->stations()[j];
    cl[i] += rlm[i] * dc_[j];
    cm[i] += rlm[i] * dc_[n + j];
    cd[i] += dc_[2 * n + j];
  }
}

void MicroflapEvaluator::initial_state(double psi, double* x) const {
  if (!m_ || !m_->active()) return;
  const ActuatorConfig& a = m_->config();
  std::fill(x, x + m_->count(), microflap_command(a, psi) / a.microflap_max);
}

}  // namespace rs::actuators
