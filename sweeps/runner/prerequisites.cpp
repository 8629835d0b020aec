#include "sweeps/runner/prerequisites.hpp"

#include <algorithm>
#include <chrono>
#include <exception>

#include "engine/case/run_case.hpp"
#include "sweeps/runner/open_loop_schema.hpp"
#include "sweeps/runner/wall_clock.hpp"

namespace rs::runner {
namespace {

// run_case with up to `retry` extra attempts. A case is a pure function of its inputs: a retry only
// helps after a transient failure (e.g. memory), so it repeats the same computation.
std::shared_ptr<const CaseResult> attempt(const CaseConfig& cfg, const CaseOptions& opt, int retry,
                                          std::string& error) {
  std::shared_ptr<const CaseResult> result;
  // At least one attempt whatever `retry` says: a case is never recorded without being computed.
  for (int k = 0; k <= std::max(retry, 0); ++k) {
    try {
      auto r = std::make_shared<const CaseResult>(run_case(cfg, opt));
      error = r->converged ? std::string{} : r->reason;
      result = std::move(r);
    } catch (const std::exception& e) {
      error = e.what();
    }
    if (error.empty()) break;
  }
  return result;
}

}  // namespace

void compute_prerequisite(const sweep::Plan& plan, Prerequisite& p, int retry,
                          actuators::TableCache* tables) {
  const auto t0 = std::chrono::steady_clock::now();
  p.config = sweep::resolve_prerequisite(plan, sweep::point(plan, *p.first));
  CaseOptions opt;
  opt.tables = tables;
  opt.stability = plan.spec.stability;
  if (!p.config.ok)
    p.error = p.config.error;
  else
    p.result = attempt(p.config.config, opt, retry, p.error);
  p.wall_s = seconds_since(t0);
}

Outcome compute_case(const sweep::Plan& plan, std::size_t case_id, const std::shared_ptr<Prerequisite>& p,
                     int retry, actuators::TableCache* tables) {
  Outcome o;
  o.prerequisite = p;
  o.point = sweep::point(plan, case_id);
  const auto t0 = std::chrono::steady_clock::now();
  const sweep::Resolved cfg = sweep::resolve(plan, o.point);
  if (!cfg.ok) {
    o.error = cfg.error;
    o.wall_s = seconds_since(t0);
    return o;
  }
  const bool open_loop = plan.spec.study == sweep::Study::open_loop;
  if (open_loop) o.actuation = actuation_text(cfg.config.actuator);
  CaseOptions opt;
  opt.tables = tables;
  opt.stability = plan.spec.stability;
  if (!p->shared) {
    o.start = kStartDefaultGuess;
  } else if (sweep::is_own_prerequisite(plan, o.point)) {
    o.start = kStartPrerequisite;
    o.result = p->result;
    o.status = p->error.empty() ? kStatusOk : kStatusFailed;
    o.error = p->error;
    o.wall_s = p->wall_s;
    return o;
  } else if (p->error.empty()) {
    o.start = kStartFromPrerequisite;
    opt.start = CaseStart{p->result->trim_rad, p->result->trim_jacobian, p->result->periodic_state,
                          p->result->wake_state};
    opt.hold_trim = open_loop && !plan.spec.retrim;
  } else if (open_loop) {
    o.start = kStartPrerequisiteFailed;
    o.error = "not computed: its baseline (" + (p->key.empty() ? "the base case" : p->key) +
              ", no actuator) " + (p->config.ok ? "failed: " : "is not a possible configuration: ") +
              p->error;
    o.wall_s = seconds_since(t0);
    return o;
  } else {
    o.start = kStartPrerequisiteFailed;
    o.note = "started from the default guess: its prerequisite (" +
             (p->key.empty() ? "the base case" : p->key) +
             (p->config.ok ? ") failed: " : ") is not a possible configuration: ") + p->error;
  }
  std::string error;
  o.result = attempt(cfg.config, opt, retry, error);
  if (!error.empty() && o.start == kStartFromPrerequisite && !opt.hold_trim) {
    // A configuration far from its prerequisite's (other blade frequencies, another inflow model) can
    // fail from that start and trim from the default guess, as `rotorsweep case` does. The fallback
    // is a function of the configuration and the prerequisite, so the bits still do not depend on
    // threads, order or resume.
    const std::string first = error;
    CaseOptions fresh;
    fresh.tables = tables;
    fresh.stability = plan.spec.stability;
    o.result = attempt(cfg.config, fresh, retry, error);
    o.start = kStartDefaultGuess;
    o.note = "started from the default guess: from its prerequisite (" +
             (p->key.empty() ? "the base case" : p->key) + ") it failed: " + first;
  }
  o.status = error.empty() ? kStatusOk : kStatusFailed;
  o.error = error.empty() || o.note.empty() ? error : error + " (" + o.note + ")";
  o.wall_s = seconds_since(t0);
  return o;
}

}  // namespace rs::runner
