add_library(pdw_sim STATIC
  simulate.cpp
  simulation_thread.cpp
  walker_sim.cpp
  ode/canonical_quaternion.cpp
  ode/ode_library.cpp
  ode/ode_world.cpp
  ode/walker_bodies.cpp
  ode/walker_mass.cpp)
target_include_directories(pdw_sim PUBLIC ${PDW_SOURCE_ROOT}/src)
target_link_libraries(pdw_sim PUBLIC pdw_model pdw_core PRIVATE PkgConfig::ODE Threads::Threads)
# sim/ode/ is ODE inside the library: not part of the installed interface.
pdw_install_library(pdw_sim EXCLUDE ode/)
