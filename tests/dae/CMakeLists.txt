# unit tests of bondsim::dae (the IDA solver half)
bondsim_add_gtest(dae_tests
  SOURCES
    test_systems.cpp
    sparse_pattern_test.cpp
    solver_options_test.cpp
    jacobian_check_test.cpp
    ida_solver_test.cpp
    ida_solver_output_test.cpp
    ida_solver_error_test.cpp
    ida_solver_roots_test.cpp
    ida_solver_options_test.cpp
    ida_solver_quadrature_test.cpp
    time_signals_test.cpp
    gauss_kronrod_test.cpp
  LIBS bondsim::dae GTest::gmock
  LABELS unit)
# the quadrature rule is a detail of the solver, tested on its own
target_include_directories(dae_tests PRIVATE ${PROJECT_SOURCE_DIR}/libs/dae/src)

# unit tests of the equation compiler (models built in memory)
bondsim_add_gtest(dae_compiler_tests
  SOURCES
    compiler_test_models.cpp
    compiler_run_helpers.cpp
    compiler_closed_form_test.cpp
    compiler_structure_test.cpp
    compiler_event_test.cpp
    compiler_error_test.cpp
    compiler_signal_test.cpp
    compiler_partition_test.cpp
    compiler_tolerance_test.cpp
    compiler_time_signal_test.cpp
    index_reduction_test.cpp
    algebraic_loops_test.cpp
    compiler_scaling_test.cpp
    live_parameter_test.cpp
  LIBS bondsim::dae bondsim::expr bondsim::bondgraph
  LABELS unit)
# the scaling test drives the output partition, a detail of the compiler, directly
target_include_directories(dae_compiler_tests PRIVATE ${PROJECT_SOURCE_DIR}/libs/dae/src)

# energy accounting on every model under models/, a non-conservative TF, closed forms
bondsim_add_gtest(dae_energy_tests
  SOURCES energy_run.cpp energy_balance_test.cpp
  LIBS bondsim::dae bondsim::bondgraph
  LABELS unit)
