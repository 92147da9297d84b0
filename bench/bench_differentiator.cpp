// Cost of one differentiator update (one controller tick) per kind and order.
#include <benchmark/benchmark.h>

#include <cmath>

#include "ehagp/estimate/differentiator.hpp"

namespace {

void run(benchmark::State& state, ehagp::DifferentiatorKind kind, ehagp::LevantDiscretization disc) {
  ehagp::DifferentiatorParams p;
  p.kind = kind;
  p.order = static_cast<int>(state.range(0));
  p.discretization = disc;
  p.lipschitz = 1.0;
  auto d = ehagp::make_differentiator(p);
  double t = 0.0;
  for (auto _ : state) {
    t += 0.01;
    d->update(std::sin(t), 0.01);
    benchmark::DoNotOptimize(d->estimate(p.order));
  }
}

void BM_LevantEuler(benchmark::State& s) { run(s, ehagp::DifferentiatorKind::kLevant, ehagp::LevantDiscretization::kExplicitEuler); }
void BM_LevantProper(benchmark::State& s) { run(s, ehagp::DifferentiatorKind::kLevant, ehagp::LevantDiscretization::kProper); }
void BM_LevantImplicit(benchmark::State& s) { run(s, ehagp::DifferentiatorKind::kLevant, ehagp::LevantDiscretization::kImplicit); }
void BM_BackwardDifference(benchmark::State& s) { run(s, ehagp::DifferentiatorKind::kBackwardDifference, ehagp::LevantDiscretization::kProper); }
void BM_HighGain(benchmark::State& s) { run(s, ehagp::DifferentiatorKind::kHighGain, ehagp::LevantDiscretization::kProper); }

}  // namespace

BENCHMARK(BM_LevantEuler)->DenseRange(1, 5);
BENCHMARK(BM_LevantProper)->DenseRange(1, 5);
BENCHMARK(BM_LevantImplicit)->DenseRange(1, 5);
BENCHMARK(BM_BackwardDifference)->DenseRange(1, 5);
BENCHMARK(BM_HighGain)->DenseRange(1, 5);
