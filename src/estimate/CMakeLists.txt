ehagp_add_piece(estimate
  SOURCES differentiator.cpp differentiator_base.cpp levant_differentiator.cpp backward_difference.cpp high_gain_observer.cpp
  DEPS ehagp_common)
