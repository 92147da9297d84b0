#include "ehagp/control/controller_kinds.hpp"

#include <array>
#include <vector>

#include "ehagp/common/field_error.hpp"
#include "ehagp/common/name_table.hpp"
#include "ehagp/control/controller.hpp"
#include "ehagp/control/servo_controller.hpp"

namespace ehagp {
namespace {

std::unique_ptr<Controller> make_smc(const ControllerParams& p, const TrajectoryParams& t, double tc, OracleAccess a) {
  return std::make_unique<SmcController>(p, t, tc, a);
}
std::unique_ptr<Controller> make_p_ff(const ControllerParams& p, const TrajectoryParams& t, double tc, OracleAccess) {
  return std::make_unique<ServoController>(p, p.p_ff, false, t, tc);
}
std::unique_ptr<Controller> make_pid_ff(const ControllerParams& p, const TrajectoryParams& t, double tc, OracleAccess) {
  return std::make_unique<ServoController>(p, p.pid_ff, true, t, tc);
}

constexpr std::string_view kSmcReads =
    "[controller] (lambda, phi, eta, b_hat, f_hat, boundary_layer, sliding_bandwidth_rad_s, u_max_V, nominal_model, "
    "label), [nominal] when nominal_model, [differentiator], [jerk_differentiator] for that label";

constexpr std::array<ControllerKind, 5> kKinds{{
    {"smc", "SMC", "C0", "plain SMC (eq. 12) with the constant kappa, no compensator",
     "[controller] (lambda, phi, eta, b_hat, f_hat, kappa, boundary_layer, sliding_bandwidth_rad_s, u_max_V, "
     "nominal_model), [nominal] when nominal_model, [differentiator]",
     false, true, CompensatorKind::kNone, nullptr, make_smc},
    {"smc-gp", "SMC+GPR", "C3", "SMC + online GP compensation (the paper, Algorithm 1)", "as smc but kappa from the GP; and [gp]", false,
     true, CompensatorKind::kGp, nullptr, make_smc},
    {"smc-oracle", "SMC+oracle", "0.45", "SMC + the true d (simulator only: the bound a compensator can reach)", kSmcReads, true, true,
     CompensatorKind::kOracle, nullptr, make_smc},
    {"p-ff", "P+FF", "C2", "P position loop + lag, model feed-forward, dead-zone inverse (the textbook servo)",
     "[p_ff], [nominal], controller.u_max_V, controller.feedforward_lead_ticks, [differentiator] (x_hat only)", false, false, CompensatorKind::kNone,
     &ControllerParams::p_ff, make_p_ff},
    {"pid-ff", "PID+FF", "C4", "PID (derivative on the estimate, anti-windup) + the same feed-forward",
     "[pid_ff], [nominal], controller.u_max_V, controller.feedforward_lead_ticks, [differentiator] (x_hat' of the D term)", false, false,
     CompensatorKind::kNone, &ControllerParams::pid_ff, make_pid_ff},
}};

}  // namespace

std::span<const ControllerKind> controller_kinds() noexcept { return kKinds; }

std::vector<std::string_view> controller_kind_names() {
  std::vector<std::string_view> names;
  names.reserve(kKinds.size());
  for (const ControllerKind& k : kKinds) names.push_back(k.name);
  return names;
}

std::vector<std::string_view> default_compare_kinds() {
  std::vector<std::string_view> names;
  for (const ControllerKind& k : kKinds) {
    if (!k.simulator_only) names.push_back(k.name);
  }
  return names;
}

const ControllerKind& controller_kind(std::string_view name) {
  for (const ControllerKind& k : kKinds) {
    if (k.name == name) return k;
  }
  const std::vector<std::string_view> names = controller_kind_names();
  throw_unknown_name("controller.kind", name, names);
}

std::unique_ptr<Controller> make_controller(const ControllerParams& params, const TrajectoryParams& trajectory,
                                            double control_period_s, OracleAccess access) {
  return controller_kind(params.kind).make(params, trajectory, control_period_s, access);
}

}  // namespace ehagp
