#include "ehagp/estimate/differentiator.hpp"

#include <array>
#include <stdexcept>
#include <string>

#include "ehagp/common/field_error.hpp"
#include "ehagp/common/validate.hpp"
#include "ehagp/estimate/backward_difference.hpp"
#include "ehagp/estimate/high_gain_observer.hpp"
#include "ehagp/estimate/levant_differentiator.hpp"

namespace ehagp {

namespace {

constexpr std::array<Named<DifferentiatorKind>, 3> kKindNames{{
    {"levant", DifferentiatorKind::kLevant},
    {"backward-difference", DifferentiatorKind::kBackwardDifference},
    {"high-gain", DifferentiatorKind::kHighGain},
}};

constexpr std::array<Named<LevantDiscretization>, 3> kDiscretizationNames{{
    {"euler", LevantDiscretization::kExplicitEuler},
    {"proper", LevantDiscretization::kProper},
    {"implicit", LevantDiscretization::kImplicit},
}};

}  // namespace

std::span<const Named<DifferentiatorKind>> mode_names(DifferentiatorKind) noexcept { return kKindNames; }
std::span<const Named<LevantDiscretization>> mode_names(LevantDiscretization) noexcept { return kDiscretizationNames; }

void DifferentiatorParams::validate(std::string_view section) const {
  const auto key = [section](const char* name) { return std::string(section) + "." + name; };
  require_in_range(key("order"), order, 1, kMaxDifferentiatorOrder);
  if (kind == DifferentiatorKind::kLevant) require_positive(key("lipschitz"), lipschitz);
  if (kind == DifferentiatorKind::kHighGain) {
    require_positive(key("high_gain_bandwidth_rad_s"), high_gain_bandwidth_rad_s);
  }
  const bool substepping = kind == DifferentiatorKind::kLevant && discretization != LevantDiscretization::kImplicit;
  if (substepping) {
    require_in_range(key("substeps"), substeps, 1, 1000);
  } else if (substeps != 1) {
    throw FieldError(key("substeps"), std::to_string(substeps),
                     "1 unless kind = \"levant\" with discretization \"euler\" or \"proper\"");
  }
}

std::unique_ptr<Differentiator> make_differentiator(const DifferentiatorParams& params) {
  params.validate();
  switch (params.kind) {
    case DifferentiatorKind::kBackwardDifference: return std::make_unique<BackwardDifference>(params.order);
    case DifferentiatorKind::kHighGain:
      return std::make_unique<HighGainObserver>(params.order, params.high_gain_bandwidth_rad_s);
    case DifferentiatorKind::kLevant: break;
  }
  return std::make_unique<LevantDifferentiator>(params.order, params.lipschitz, params.discretization,
                                                params.substeps);
}

}  // namespace ehagp
