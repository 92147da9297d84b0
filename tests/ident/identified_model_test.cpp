// plant_from_identified: a physical plant whose derived quantities are the
// identified ones, for the paper's plant and plants changed by +-30%; the
// known values are kept; --known parsing.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "ehagp/ident/identified_model.hpp"

namespace ehagp {
namespace {

void expect_same_quantities(const IdentifiedModel& a, const IdentifiedModel& b) {
  EXPECT_NEAR(a.a1, b.a1, 1e-9 * a.a1);
  EXPECT_NEAR(a.a2, b.a2, 1e-9 * a.a2);
  EXPECT_NEAR(a.b_left, b.b_left, 1e-9 * a.b_left);
  EXPECT_NEAR(a.b_right, b.b_right, 1e-9 * a.b_right);
  EXPECT_EQ(a.deadzone_left_V, b.deadzone_left_V);
  EXPECT_EQ(a.deadzone_right_V, b.deadzone_right_V);
}

TEST(PlantFromIdentified, PaperPlantRoundTrips) {
  const EhaParams truth;
  const IdentifiedModel m = identified_of(truth);
  const EhaParams p = plant_from_identified(m, KnownParams{});
  expect_same_quantities(m, identified_of(p));
  // With every free choice at the paper's value the paper's plant comes back.
  EXPECT_NEAR(p.bulk_modulus_Pa, truth.bulk_modulus_Pa, 1e-6 * truth.bulk_modulus_Pa);
  EXPECT_NEAR(p.load_damping_Ns_m, truth.load_damping_Ns_m, 1e-6 * truth.load_damping_Ns_m);
  EXPECT_NEAR(p.valve_gain_left_m_V, truth.valve_gain_left_m_V, 1e-9 * truth.valve_gain_left_m_V);
}

TEST(PlantFromIdentified, ChangedPlantsRoundTripWithTheirKnownValues) {
  for (const double f : {0.7, 1.3}) {
    EhaParams truth;
    truth.bulk_modulus_Pa *= f;
    truth.load_mass_kg *= 2.0 - f;
    truth.supply_pressure_Pa *= f;
    truth.valve_gain_left_m_V *= 2.0 - f;
    truth.valve_gain_right_m_V *= f;
    truth.deadzone_left_V *= f;
    truth.deadzone_right_V *= 2.0 - f;
    KnownParams known;
    known.load_mass_kg = truth.load_mass_kg;
    known.supply_pressure_Pa = truth.supply_pressure_Pa;
    const IdentifiedModel m = identified_of(truth);
    const EhaParams p = plant_from_identified(m, known);
    expect_same_quantities(m, identified_of(p));
    EXPECT_EQ(p.load_mass_kg, truth.load_mass_kg);
    EXPECT_EQ(p.supply_pressure_Pa, truth.supply_pressure_Pa);
    EXPECT_NEAR(p.bulk_modulus_Pa, truth.bulk_modulus_Pa, 1e-6 * truth.bulk_modulus_Pa) << f;
  }
}

TEST(PlantFromIdentified, HeavyDampingMovesIntoTheLeakage) {
  IdentifiedModel m = identified_of(EhaParams{});
  m.a2 = 1.0;  // below the leakage's own 12.7 1/s: no B >= 0 gives it with the paper's Ctp
  const EhaParams p = plant_from_identified(m, KnownParams{});
  EXPECT_EQ(p.load_damping_Ns_m, 0.0);
  expect_same_quantities(m, identified_of(p));
}

TEST(PlantFromIdentified, RejectsUnphysicalModels) {
  IdentifiedModel m = identified_of(EhaParams{});
  m.a1 = 1.0;  // below K / M = 1.5
  EXPECT_THROW(plant_from_identified(m, {}), std::invalid_argument);
  m = identified_of(EhaParams{});
  m.b_left = -1.0;
  EXPECT_THROW(plant_from_identified(m, {}), std::invalid_argument);
  m = identified_of(EhaParams{});
  m.deadzone_left_V = 2.0;
  EXPECT_THROW(plant_from_identified(m, {}), std::invalid_argument);
}

TEST(ParseKnown, KeysAndErrors) {
  const KnownParams k = parse_known("A_p=1.2e-3,M=40,V_t=5e-4,P_s=8e6");
  EXPECT_EQ(*k.piston_area_m2, 1.2e-3);
  EXPECT_EQ(*k.load_mass_kg, 40.0);
  EXPECT_EQ(*k.total_volume_m3, 5e-4);
  EXPECT_EQ(*k.supply_pressure_Pa, 8e6);
  EXPECT_FALSE(parse_known("").load_mass_kg.has_value());
  EXPECT_THROW(parse_known("mass=40"), std::invalid_argument);
  EXPECT_THROW(parse_known("M=-1"), std::invalid_argument);
  EXPECT_THROW(parse_known("M=40kg"), std::invalid_argument);
  EXPECT_THROW(parse_known("M"), std::invalid_argument);
}

}  // namespace
}  // namespace ehagp
