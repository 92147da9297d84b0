// update() must not allocate (DESIGN.md, hot path): count global operator new
// calls around a run of updates, as Drake's LimitMalloc does.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "ehagp/estimate/differentiator.hpp"
#include "support/counting_new.hpp"

namespace ehagp {
namespace {

TEST(DifferentiatorAllocation, UpdateDoesNotAllocate) {
  for (const auto kind : {DifferentiatorKind::kLevant, DifferentiatorKind::kBackwardDifference, DifferentiatorKind::kHighGain}) {
    for (auto disc : {LevantDiscretization::kExplicitEuler, LevantDiscretization::kProper, LevantDiscretization::kImplicit}) {
      DifferentiatorParams p;
      p.kind = kind;
      p.order = 5;
      p.discretization = disc;
      auto d = make_differentiator(p);
      test::CountAllocations counter;
      double t = 0.0;
      for (int k = 0; k < 2000; ++k) {
        const double tau = 0.01 * (1.0 + 0.3 * std::sin(k));
        t += tau;
        d->update(std::sin(t), tau);
      }
      EXPECT_EQ(counter.count(), 0) << mode_name(kind) << " " << mode_name(disc);
    }
  }
}

}  // namespace
}  // namespace ehagp
