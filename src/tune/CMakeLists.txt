# `ehagp tune` (docs/tune.md): the first guess from an identified plant, the knobs,
# the robust cost through the sweep engine, the coordinate search.
ehagp_add_piece(tune
  SOURCES plant_file.cpp first_guess.cpp knobs.cpp robust_cost.cpp search.cpp plain_gain.cpp
  DEPS ehagp_sweep ehagp_ident tomlplusplus::tomlplusplus)
