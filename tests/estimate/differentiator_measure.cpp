// Measurement program behind docs/differentiator.md and its figure (not a
// test): worst estimation errors after convergence for every scheme, order,
// signal, noise level and sampling period, as CSV on stdout:
//   experiment,scheme,order,signal,noise,tau,i,error
// Run by tools/plot_differentiator.py.
#include <cstdio>
#include <string>
#include <vector>

#include "signals.hpp"

namespace ehagp::test {
namespace {

struct Scheme {
  std::string name;
  DifferentiatorParams params;
};

std::vector<Scheme> schemes(int order, double lipschitz) {
  std::vector<Scheme> s = {{"euler", levant(order, lipschitz, LevantDiscretization::kExplicitEuler)},
                           {"proper", levant(order, lipschitz, LevantDiscretization::kProper)},
                           {"implicit", levant(order, lipschitz, LevantDiscretization::kImplicit)}};
  DifferentiatorParams bd;
  bd.kind = DifferentiatorKind::kBackwardDifference;
  bd.order = order;
  s.push_back({"backward-difference", bd});
  DifferentiatorParams hg;
  hg.kind = DifferentiatorKind::kHighGain;
  hg.order = order;
  hg.high_gain_bandwidth_rad_s = 50.0;
  s.push_back({"high-gain", hg});
  return s;
}

struct NamedSignal {
  std::string name;
  Signal f;
  double lipschitz;  // bound on |f^(n+1)| for the order at hand
};

void emit(const char* experiment, const std::string& scheme, int order, const std::string& signal, double noise,
          double tau, const Errors& e) {
  for (int i = 0; i <= order; ++i) {
    std::printf("%s,%s,%d,%s,%.3g,%.6g,%d,%.6e\n", experiment, scheme.c_str(), order, signal.c_str(), noise, tau, i,
                e[i]);
  }
}

void run() {
  std::printf("experiment,scheme,order,signal,noise,tau,i,error\n");
  const std::vector<double> taus = {0.04, 0.02, 0.01, 0.005, 0.0025, 0.00125};
  for (int n = 1; n <= kMaxDifferentiatorOrder; ++n) {
    std::array<double, 6> c{0.3, -0.4, 0.05, -0.002, 1e-4, -2e-6};
    for (int k = n + 1; k < 6; ++k) c[k] = 0.0;
    const std::vector<NamedSignal> signals = {
        {"sin", sine(1.0, 1.0), 1.0},
        {"two-tone", two_tone(), 1.0 + 0.5 * std::pow(2.0, n + 1)},
        {"polynomial", polynomial(c), 1.0},
    };
    for (const auto& sig : signals) {
      for (double noise : {0.0, 1e-4}) {
        if (noise > 0.0 && sig.name != "sin") continue;
        for (const auto& s : schemes(n, sig.lipschitz)) {
          for (double tau : taus) {
            RunOptions o;
            o.tau = tau;
            o.duration = 30.0;
            o.measure_from = 15.0;
            o.noise = noise;
            auto d = make_differentiator(s.params);
            emit("tau", s.name, n, sig.name, noise, tau, worst_errors(*d, sig.f, o));
          }
        }
      }
    }
    // Noise: tau small enough for the noise term to dominate.
    for (double noise : {1e-2, 1e-3, 1e-4, 1e-5}) {
      for (const auto& s : schemes(n, 1.0)) {
        if (s.params.kind != DifferentiatorKind::kLevant) continue;
        RunOptions o;
        o.tau = 2.5e-4;
        o.duration = 25.0;
        o.measure_from = 12.0;
        o.noise = noise;
        auto d = make_differentiator(s.params);
        emit("noise", s.name, n, "sin", noise, o.tau, worst_errors(*d, sine(1.0, 1.0), o));
      }
    }
  }
}

}  // namespace
}  // namespace ehagp::test

int main() { ehagp::test::run(); }
