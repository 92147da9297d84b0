#pragma once
// The plant file that `ehagp identify` writes (docs/identify.md, "plant.toml"),
// read for `ehagp tune`: its [plant] (a loadable plant whose derived a1, a2 and
// gains are the identified ones) and the [identified] a1, b_left, b_right that
// the first guess needs.

#include <optional>
#include <string>

#include "ehagp/ident/quality_gate.hpp"
#include "ehagp/plant/eha_params.hpp"

namespace ehagp {

struct IdentifiedPlant {
  std::string path;
  EhaParams plant;       // [plant]
  double a1 = 0.0;       // [identified] a1, 1/s^2
  double b_left = 0.0;   // [identified] b_left, m/(s^3 V)
  double b_right = 0.0;  // [identified] b_right, m/(s^3 V)
  // [identified] gate_*: the quality gate's figures; none in a file written by hand or by an older identify.
  std::optional<QualityFigures> gate;
};

// Reads path. Throws ConfigError (a bad input, exit 2) naming the file and what is
// missing when it is not a readable TOML file, has no [plant] table, or has no
// [identified] table with finite positive a1, b_left and b_right, or holds only
// some of the gate's figures, or one that is not a number. Allocates.
IdentifiedPlant read_identified_plant(const std::string& path);

}  // namespace ehagp
