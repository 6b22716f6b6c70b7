pdw_add_test(pdw_sim_tests
  SOURCES walker_mass_test.cpp walker_bodies_test.cpp swing_energy_test.cpp walker_sim_test.cpp determinism_test.cpp ode_error_test.cpp sim_settings_test.cpp
  LIBS pdw_sim PkgConfig::ODE Threads::Threads)
