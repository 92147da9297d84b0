ehagp_add_piece(control
  SOURCES controller_modes.cpp model_feedforward.cpp calibrated_gain.cpp sampled_reference.cpp trajectory.cpp gp_features.cpp gp_window.cpp compensator.cpp controller.cpp
  DEPS ehagp_common ehagp_plant ehagp_estimate ehagp_gp)
