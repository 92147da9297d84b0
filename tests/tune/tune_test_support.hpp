#pragma once
// A synthetic identified plant for the tune tests: the paper's plant with beta_e,
// M and the valve gains changed (as plant B of tools/identify_table.py, milder),
// and the identified quantities an exact identification would give.

#include "ehagp/plant/eha_params.hpp"
#include "ehagp/tune/plant_file.hpp"

namespace ehagp::test {

inline EhaParams synthetic_true_plant() {
  EhaParams p;
  p.bulk_modulus_Pa *= 0.8;
  p.load_mass_kg *= 1.2;
  p.valve_gain_left_m_V *= 0.9;
  p.valve_gain_right_m_V *= 1.1;
  return p;
}

inline IdentifiedPlant synthetic_identified() {
  IdentifiedPlant id;
  id.path = "synthetic";
  id.plant = synthetic_true_plant();
  const DerivedQuantities q = derived_quantities(id.plant);
  id.a1 = q.a.a1;
  id.b_left = q.b_at_rest_left;
  id.b_right = q.b_at_rest_right;
  return id;
}

}  // namespace ehagp::test
