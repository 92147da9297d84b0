ehagp_add_piece(ident
  SOURCES excitation.cpp experiment.cpp identified_model.cpp linear_estimate.cpp output_error_fit.cpp quality_gate.cpp
  DEPS ehagp_plant ehagp_integrate ehagp_sim Ceres::ceres)
