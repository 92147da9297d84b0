#include "ehagp/control/controller_modes.hpp"

#include <array>

namespace ehagp {
namespace {

constexpr std::array<Named<CompensatorKind>, 3> kCompensatorNames{{
    {"none", CompensatorKind::kNone},
    {"gp", CompensatorKind::kGp},
    {"oracle", CompensatorKind::kOracle},
}};

constexpr std::array<Named<LabelSource>, 5> kLabelNames{{
    {"estimate-difference", LabelSource::kEstimateDifference},
    {"jerk-differentiator", LabelSource::kJerkDifferentiator},
    {"oracle", LabelSource::kOracle},
    {"feedback-error", LabelSource::kFeedbackError},
    {"reference-residual", LabelSource::kReferenceResidual},
}};

constexpr std::array<Named<BoundaryLayer>, 4> kBoundaryLayerNames{{
    {"fixed", BoundaryLayer::kFixed},
    {"sampled", BoundaryLayer::kSampled},
    {"bandwidth", BoundaryLayer::kBandwidth},
    {"linear", BoundaryLayer::kLinear},
}};

constexpr std::array<Named<GpPriorMean>, 2> kPriorMeanNames{{
    {"zero", GpPriorMean::kZero},
    {"held-input", GpPriorMean::kHeldInput},
}};

constexpr std::array<Named<GpBasis>, 2> kBasisNames{{
    {"none", GpBasis::kNone},
    {"valve", GpBasis::kValve},
}};

constexpr std::array<Named<FeedforwardKind>, 2> kFeedforwardNames{{
    {"none", FeedforwardKind::kNone},
    {"model-inverse", FeedforwardKind::kModelInverse},
}};

constexpr std::array<Named<DifferentiatedSignal>, 2> kDifferentiatedSignalNames{{
    {"position", DifferentiatedSignal::kPosition},
    {"tracking-error", DifferentiatedSignal::kTrackingError},
}};

constexpr std::array<Named<GainRule>, 2> kGainRuleNames{{
    {"paper", GainRule::kPaper},
    {"conformal", GainRule::kConformal},
}};

constexpr std::array<Named<ResidualKind>, 2> kResidualNames{{
    {"tick", ResidualKind::kTick},
    {"reference", ResidualKind::kReference},
}};

constexpr std::array<Named<ServoFeedforward>, 4> kServoFeedforwardNames{{
    {"none", ServoFeedforward::kNone},
    {"velocity", ServoFeedforward::kVelocity},
    {"acceleration", ServoFeedforward::kAcceleration},
    {"model", ServoFeedforward::kModel},
}};

}  // namespace

std::span<const Named<CompensatorKind>> mode_names(CompensatorKind) noexcept { return kCompensatorNames; }
std::span<const Named<LabelSource>> mode_names(LabelSource) noexcept { return kLabelNames; }
std::span<const Named<BoundaryLayer>> mode_names(BoundaryLayer) noexcept { return kBoundaryLayerNames; }
std::span<const Named<GpPriorMean>> mode_names(GpPriorMean) noexcept { return kPriorMeanNames; }
std::span<const Named<GpBasis>> mode_names(GpBasis) noexcept { return kBasisNames; }
std::span<const Named<FeedforwardKind>> mode_names(FeedforwardKind) noexcept { return kFeedforwardNames; }
std::span<const Named<DifferentiatedSignal>> mode_names(DifferentiatedSignal) noexcept {
  return kDifferentiatedSignalNames;
}
std::span<const Named<GainRule>> mode_names(GainRule) noexcept { return kGainRuleNames; }
std::span<const Named<ResidualKind>> mode_names(ResidualKind) noexcept { return kResidualNames; }
std::span<const Named<ServoFeedforward>> mode_names(ServoFeedforward) noexcept { return kServoFeedforwardNames; }

}  // namespace ehagp
