# unit tests of bondsim::expr
bondsim_add_gtest(expr_tests
  SOURCES
    parser_test.cpp
    parse_error_test.cpp
    printer_test.cpp
    functions_test.cpp
    simplify_test.cpp
    derivative_test.cpp
    jacobian_test.cpp
    substitute_test.cpp
    tape_test.cpp
    program_api_test.cpp
    depth_limit_test.cpp
    locale_test.cpp
    allocation_counter.cpp
  LIBS bondsim::expr bondsim_test_support
  LABELS unit)
