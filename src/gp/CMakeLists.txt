ehagp_add_piece(gp
  SOURCES gp_hyperparameters.cpp rbf_kernel.cpp prior_mean.cpp window_policy.cpp
          sliding_cholesky.cpp sliding_cholesky_wide.cpp mirrored_rows.cpp online_gp.cpp basis_regression.cpp shared_online_gp.cpp marginal_likelihood.cpp lbfgsb.cpp hyperparameter_fit.cpp
  DEPS ehagp_common Eigen3::Eigen)
# The factor's loops in 256-bit vectors also in their AVX-512 copy: on this project's machine
# (AMD Zen 4) the fused update and solve ran at 0.41 instead of 0.70 cycles per entry with ymm
# instead of zmm registers, the same bits (lane by lane the same operations; docs/benchmarks.md,
# issue 25 round four). sliding_cholesky_wide.cpp keeps 512 bits for the pass over a factor that
# comes from memory (SlidingCholesky::kWidePassFrom); the kernel's exponentials too (faster there).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(sliding_cholesky.cpp PROPERTIES COMPILE_OPTIONS "-mprefer-vector-width=256")
endif()
