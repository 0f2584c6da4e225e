cf_add_module_test(primo
  anderson_history_test.cpp
  bilinear_energy_test.cpp
  exact_skip_test.cpp
  horn_fit_test.cpp
  secant_history_test.cpp
  truncated_newton_test.cpp
  primo_solver_test.cpp)
