#pragma once
// The one list of a scenario's configurable fields: section, key, member and
// documentation. The TOML loader, the dumper and `--set` all walk this list,
// so a field cannot be loadable but not dumpable, or the other way round.

#include "ehagp/scenario/scenario.hpp"

namespace ehagp {

// The plant's fields under a section: [plant] (the true plant) and [nominal]
// (the controller's nominal model).
template <class Visitor>
void visit_plant_fields(const char* section, EhaParams& p, Visitor& v) {
  v(section, "supply_pressure_Pa", p.supply_pressure_Pa, "Ps, supply pressure, Pa, > 0");
  v(section, "fluid_density_kg_m3", p.fluid_density_kg_m3, "rho, fluid density, kg/m^3, > 0");
  v(section, "discharge_coefficient", p.discharge_coefficient, "Cd, > 0");
  v(section, "orifice_width_m", p.orifice_width_m, "omega, orifice area gradient, m, > 0");
  v(section, "piston_area_m2", p.piston_area_m2, "Ap, piston area, m^2, > 0");
  v(section, "leakage_coefficient_m3_sPa", p.leakage_coefficient_m3_sPa, "Ctp, total leakage, m^3/(s Pa), >= 0");
  v(section, "bulk_modulus_Pa", p.bulk_modulus_Pa, "beta_e, effective bulk modulus, Pa, > 0");
  v(section, "total_volume_m3", p.total_volume_m3, "Vt, total volume, m^3, > 0");
  v(section, "load_mass_kg", p.load_mass_kg, "M, load mass, kg, > 0");
  v(section, "load_damping_Ns_m", p.load_damping_Ns_m, "B, load damping, N s/m, >= 0");
  v(section, "load_stiffness_N_m", p.load_stiffness_N_m, "K, load stiffness, N/m, >= 0");
  v(section, "valve_gain_left_m_V", p.valve_gain_left_m_V, "kl, spool slope left of the dead zone, m/V, > 0");
  v(section, "valve_gain_right_m_V", p.valve_gain_right_m_V, "kr, spool slope right of the dead zone, m/V, > 0");
  v(section, "deadzone_left_V", p.deadzone_left_V, "delta_l, left dead-zone edge, V, < deadzone_right_V");
  v(section, "deadzone_right_V", p.deadzone_right_V, "delta_r, right dead-zone edge, V");
}

// v(section, key, member, doc) for every field; member is one of double&, bool&,
// int&, std::size_t&, std::uint64_t&, std::string&, std::vector<double>&,
// std::vector<std::string>&, LevantDiscretization&.
template <class Visitor>
void visit_scenario_fields(Scenario& s, Visitor&& v) {
  v("scenario", "name", s.name, "name written into metrics.json");
  v("scenario", "description", s.description, "free text");

  visit_plant_fields("plant", s.plant, v);
  v("plant", "valve_bandwidth_hz", s.plant.valve_bandwidth_hz,
    "f_v, first-order spool lag before the dead zone, Hz, >= 0 (0 = off: the third-order model)");

  SimulationParams& sim = s.simulation;
  v("simulation", "sim_rate_hz", sim.sim_rate_hz, "plant integration rate, Hz, in [1, 1e7]");
  v("simulation", "control_rate_hz", sim.control_rate_hz, "controller rate, Hz; sim_rate_hz / control_rate_hz an integer");
  v("simulation", "duration_s", sim.duration_s, "simulated time, s, in [0, 1e6]");
  v("simulation", "integrator", sim.integrator, "rk4 (the paper) | cvode (adaptive reference)");
  v("simulation", "cvode_rtol", sim.cvode_rtol, "relative tolerance of cvode, in [1e-14, 1e-2]");
  v("simulation", "actuation_delay_ticks", sim.actuation_delay_ticks,
    "the command answering sample k applied from tick k + d (a rig link's delay: 1 for rig-sim), whole ticks in [0, 1000]");
  v("divergence", "max_abs_position_m", sim.divergence.max_abs_position_m, "stop when |x| exceeds this, m, > 0");
  v("divergence", "max_abs_velocity_m_s", sim.divergence.max_abs_velocity_m_s, "stop when |x'| exceeds this, m/s, > 0");
  v("divergence", "max_abs_u_V", sim.divergence.max_abs_u_V, "stop when |u| exceeds this, V, > 0");
  v("divergence", "max_error_per_range", sim.divergence.max_error_per_range,
    "stop when |x - x_d| exceeds this times the trajectory's range (max x_d - min x_d), >= 0 (0 = off)");

  v("sensor", "noise_std_m", s.sensor.noise_std_m, "std of Gaussian position noise, m, >= 0");
  v("sensor", "quantization_m", s.sensor.quantization_m, "position resolution, m, >= 0 (0 = none)");
  v("sensor", "seed", s.sensor.seed, "noise seed, integer >= 0");
  v("sensor", "delay_ticks", s.sensor.delay_ticks, "transport delay, whole controller ticks, in [0, 1000] (0 = none)");
  v("sensor", "nonlinearity_amplitude_m", s.sensor.nonlinearity_amplitude_m,
    "A of the error A sin(2 pi x / L), m, >= 0 (0 = none; magnetostrictive: 40e-6)");
  v("sensor", "nonlinearity_stroke_m", s.sensor.nonlinearity_stroke_m, "L, stroke of that error, m, > 0");

  TrajectoryParams& tr = s.trajectory;
  v("trajectory", "kind", tr.kind,
    "cosine: offset + A[1 - cos(2 pi t/T)] | sine | point-to-point | step | square | chirp | multisine | csv | "
    "external (streamed by a rig)");
  v("trajectory", "amplitude_m", tr.amplitude_m, "A, m (cosine, sine, step, square, chirp)");
  v("trajectory", "period_s", tr.period_s, "T, s, > 0 (cosine, sine, square)");
  v("trajectory", "offset_m", tr.offset_m, "offset, m (cosine, sine, step, square, chirp, multisine)");
  v("trajectory", "start_m", tr.start_m, "start position, m (point-to-point)");
  v("trajectory", "end_m", tr.end_m, "end position, m (point-to-point)");
  v("trajectory", "start_time_s", tr.start_time_s, "time the move begins, s, >= 0 (point-to-point, step, square)");
  v("trajectory", "move_time_s", tr.move_time_s, "duration of the move, s, > 0 (point-to-point)");
  v("trajectory", "rise_time_s", tr.rise_time_s,
    "duration of the smoothed step, s, > 0 (step; square: <= period_s / 2); jerk <= 52.5 |A| / rise^3");
  v("trajectory", "chirp_start_hz", tr.chirp_start_hz,
    "frequency at t = 0, Hz, >= 0 (chirp: offset + A[1 - cos(phi)], swept linearly)");
  v("trajectory", "chirp_end_hz", tr.chirp_end_hz, "frequency at chirp_time_s and after, Hz, >= 0 (chirp)");
  v("trajectory", "chirp_time_s", tr.chirp_time_s, "duration of the linear sweep, s, > 0 (chirp)");
  v("trajectory", "amplitudes_m", tr.amplitudes_m, "A_i of each sine, m, finite (multisine)");
  v("trajectory", "frequencies_hz", tr.frequencies_hz, "f_i of each sine, Hz, >= 0, as many as amplitudes_m (multisine)");
  v("trajectory", "phases_rad", tr.phases_rad, "phi_i of each sine, rad, as many as amplitudes_m (multisine)");
  v("trajectory", "file", tr.file,
    "CSV with header t,xd or t,xd,xd_dot,xd_ddot,xd_dddot (s, m, m/s, m/s^2, m/s^3), relative to the scenario file (csv)");
  v("trajectory", "smoothing_s", tr.smoothing_s,
    "window of the local cubic that smooths xd and estimates its derivatives, s, > 0 (csv without derivative columns)");

  ControllerParams& c = s.controller;
  SmcParams& smc = c.smc;
  v("controller", "kind", c.kind,
    "smc (plain SMC) | smc-gp (the paper) | smc-oracle (true d, simulator only) | p-ff | pid-ff (servo loops, "
    "[p_ff], [pid_ff]); ehagp schema --json lists what each reads");
  v("controller", "label", c.label, "GP label: estimate-difference | jerk-differentiator | oracle | feedback-error (d_hat + the law's feedback, "
    "with gp.prior_mean = zero) | reference-residual (feedback-error + a_hat^T e, model-inverse only)");
  v("controller", "lambda", smc.lambda, "lambda of eq. (10), 1/s, > 0");
  v("controller", "phi", smc.phi, "boundary layer of sat(s/phi), m/s^2, > 0");
  v("controller", "eta", smc.eta, "eta of Algorithm 1, m/s^3, >= 0");
  v("controller", "b_hat", smc.b_hat, "b_hat of eq. (12), m/(s^3 V), finite and non-zero");
  v("controller", "f_hat", smc.f_hat, "f_hat of eq. (12), m/s^3");
  v("controller", "kappa", smc.kappa, "constant kappa of plain SMC (kind = smc), m/s^3, >= 0");
  v("controller", "boundary_layer", smc.boundary_layer,
    "fixed (the paper) | sampled: phi_k = max(phi, kappa_k Tc) | bandwidth: phi_k = max(phi, kappa_k / sliding_bandwidth_rad_s) "
    "| linear: phi as given plus the linear term sliding_bandwidth_rad_s * s");
  v("controller", "sliding_bandwidth_rad_s", smc.sliding_bandwidth_rad_s,
    "omega_s of the bandwidth boundary layer (largest kappa/phi), or the linear one's gain on s, rad/s, > 0");
  v("controller", "u_max_V", smc.u_max_V, "saturation of u (every kind), V, >= 0 (0 = off)");
  v("controller", "feedforward", smc.feedforward,
    "none (the paper) | model-inverse: f_hat = -a^T x_d from [nominal] on the reference, u through its dead-zone inverse");
  v("controller", "deadzone_blend_m_s3", smc.deadzone_blend_m_s3,
    "w_0: the dead-zone inverse blends linearly for |w| < w_0, m/s^3, >= 0 (0 = exact; model-inverse)");
  v("controller", "deadzone_hold_margin_V", smc.deadzone_hold_margin_V,
    "the exact dead-zone inverse stays on the reference's branch while u is at most this far inside that branch's "
    "edge, V, >= 0 (0: it jumps to the other edge when w changes sign; model-inverse, not with deadzone_blend_m_s3)");
  v("controller", "feedforward_lead_ticks", smc.feedforward_lead_ticks,
    "the feed-forward's reference (model-inverse; p-ff, pid-ff) this many ticks ahead, >= 0 (0.5: the middle of the zero-order hold)");
  v("controller", "differentiate", smc.differentiate,
    "position: the differentiator estimates x, x', x'' from y (the paper) | tracking-error: e, e', e'' from y - x_d, "
    "x_hat = x_d + e_hat (its lag acts on the error alone)");
  v("controller", "gain_rule", smc.gain_rule,
    "paper: kappa = eta + 2|d_hat| + 2 sigma | conformal: kappa = eta + beta sigma, beta calibrated online");
  v("controller", "coverage", smc.coverage, "target share of |d - d_hat| <= beta sigma, in [0.5, 0.9999] (conformal)");
  v("controller", "conformal_step", smc.conformal_step, "gamma, the step of log beta per tick, > 0 (conformal)");
  v("controller", "residual", smc.residual,
    "tick: the oracle and d_true are eq. (11)'s d at the state (the paper) | reference: d* at the reference, what "
    "makes the model-inverse feed-forward the true plant's inverse (model-inverse only; simulator truth)");
  v("controller", "label_gain", smc.label_gain,
    "gamma of the feedback-error label d_hat[k-1] + gamma feedback[k-1], the learning gain, > 0 (1: the whole feedback)");
  v("controller", "label_observer_bandwidth_rad_s", smc.label_observer_bandwidth_rad_s,
    "the feedback-error labels' feedback from a second high-gain observer of this bandwidth, rad/s, >= 0 (0: from the "
    "feedback's own estimates; > 0 needs differentiator.kind = high-gain)");
  v("controller", "gain_floor", smc.gain_floor,
    "g_min: lambda and sliding_bandwidth_rad_s scheduled in [g_min, 1] x their values on the low-passed tracking "
    "error's peak, in (0, 1] (1: fixed gains, the paper)");
  v("controller", "full_gain_error_m", smc.full_gain_error_m,
    "e_full: the low-passed error's peak at which the full gains apply, m, > 0 (gain_floor < 1)");
  v("controller", "gain_attack_s", smc.gain_attack_s, "tau_a: the error's low-pass, s, > 0 (gain_floor < 1)");
  v("controller", "gain_release_s", smc.gain_release_s,
    "tau_r: the peak's release, how long full gains hold, s, > 0 (gain_floor < 1)");
  v("controller", "oracle_learns", c.oracle_learns,
    "smc-oracle: false: d_hat = the true residual | true: plus the window GP learning what the truth leaves in the label");
  v("controller", "nominal_model", c.nominal_model,
    "true: f_hat = -a^T x_hat and b_hat from [nominal] (replace f_hat, b_hat); the GP learns the residual");
  visit_plant_fields("nominal", c.nominal, v);
  visit_law_fields(c, v);

  for (auto [section, d] : {std::pair<const char*, DifferentiatorParams*>{"differentiator", &c.differentiator},
                            std::pair<const char*, DifferentiatorParams*>{"jerk_differentiator", &c.jerk_differentiator}}) {
    v(section, "kind", d->kind, "levant | backward-difference | high-gain");
    v(section, "order", d->order, "n: estimates the position and n derivatives, in [1, 5]");
    v(section, "lipschitz", d->lipschitz, "L, bound on |x^(n+1)|, > 0 (levant)");
    v(section, "discretization", d->discretization, "euler | proper (Livne-Levant) | implicit (levant)");
    v(section, "substeps", d->substeps, "internal sub-steps per sample, >= 1 (levant)");
    v(section, "high_gain_bandwidth_rad_s", d->high_gain_bandwidth_rad_s, "observer bandwidth, rad/s, > 0 (high-gain)");
  }

  GpCompensatorParams& gp = c.gp;
  v("gp", "window", gp.window, "capacity N of the online data set, >= 1 and <= 5000");
  v("gp", "policy", gp.policy, "fifo | keep-first | least-informative");
  v("gp", "noise_std", gp.hyper.noise_std, "sigma_eps of eq. (6), m/s^3, >= 0");
  v("gp", "signal_std", gp.hyper.signal_std, "sigma_f of eq. (14), m/s^3, > 0");
  v("gp", "lengthscales", gp.hyper.lengthscales, "gamma of eq. (14): one value (isotropic) or one per feature, > 0");
  v("gp", "features", gp.features, "GP input: subset of s, x, xdot, xddot, u_prev, xd, xd_dot, xd_ddot, u_ff (the model-inverse feed-forward, V)");
  v("gp", "feature_scales", gp.feature_scales, "one factor per feature, > 0");
  v("gp", "prior_mean", gp.prior_mean, "zero (the paper) | held-input: mu = -b_hat u[k-1], the GP learns jerk - f_hat");
  v("gp", "label_lead_ticks", gp.label_lead_ticks,
    "m: the label of tick k-1 is paired with the features of tick k-1-m (the loop's delay), 0..500 (0: the paper)");
  v("gp", "subsample", gp.subsample, "n: one pair per n labels, their mean, 1..10000 (1: the paper)");
  v("gp", "basis", gp.basis,
    "none (the paper) | valve: d_hat = h(x_d)^T beta + the GP on the rest, h the valve's gain, edge and bulk-modulus "
    "errors per branch, beta by recursive Bayesian regression (model-inverse only)");
  v("gp", "basis_prior_std", gp.basis_prior_std,
    "prior std of the basis's gain coefficients (relative; edges in V, bulk modulus / 1.5, correlated per branch), > 0");
  v("gp", "basis_noise_std", gp.basis_noise_std,
    "sigma_n of the basis regression, m/s^3, > 0: its gain per pair is h'Ph / (h'Ph + sigma_n^2)");
  v("gp", "basis_drift", gp.basis_drift, "random walk of each basis coefficient, std per sqrt(s), >= 0 (0: no forgetting)");
  v("gp", "basis_spool_share", gp.basis_spool_share,
    "share of the valve's relative gain and edge errors from its spool's gain, common to both sides (a weaker drive: "
    "lower gains, wider edges), correlating them in the prior, in [0, 1) (0: independent)");
  v("gp", "basis_residual_gp", gp.basis_residual_gp, "true: the window GP learns what the basis misses (GPML 2.7) | false: the basis alone");
  v("gp", "basis_edges_in_inverse", gp.basis_edges_in_inverse,
    "true: the dead-zone inverse jumps to each branch's learned edge | false: the basis's edge error rides in d_hat "
    "on the reference's branch (gp.basis = valve only)");
}

}  // namespace ehagp
