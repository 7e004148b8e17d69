# the repository's models run end to end: the Robotino reference, and the compiler features the
# full Robotino model still needs (modulated bond-graph elements)
bondsim_add_gtest(robotino_model_test
  SOURCES robotino_test.cpp modulated_element_test.cpp dependent_inertia_test.cpp robotino_run.cpp
  LIBS bondsim::dae bondsim::bondgraph
  LABELS unit)

# the hybrid examples (models/examples/hybrid) against closed forms and independent references
bondsim_add_gtest(hybrid_examples_test
  SOURCES hybrid_examples_test.cpp example_run.cpp
  LIBS bondsim::dae bondsim::bondgraph
  LABELS unit)

# the derivative-causality examples (models/examples/derivative_causality): index reduction
bondsim_add_gtest(derivative_causality_examples_test
  SOURCES derivative_causality_examples_test.cpp example_run.cpp
  LIBS bondsim::dae bondsim::bondgraph
  LABELS unit)

# the causal strokes of every model under models/ against the rules of causality assignment
bondsim_add_gtest(causality_test
  SOURCES causality_test.cpp robotino_run.cpp
  LIBS bondsim::dae bondsim::bondgraph
  LABELS unit)

# the Robotino's equation counts in README.md, docs/robotino.md and models/robotino/README.md
# are the ones bondsim-cli info prints (and a doc with a stale count is refused by name)
add_test(NAME robotino_docs_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/robotino_docs_test.sh $<TARGET_FILE:bondsim-cli>
          ${PROJECT_SOURCE_DIR})
add_test(NAME malformed_robotino_docs_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/malformed_robotino_docs_test.sh
          ${CMAKE_CURRENT_SOURCE_DIR}/robotino_docs_test.sh $<TARGET_FILE:bondsim-cli>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(robotino_docs_test malformed_robotino_docs_test PROPERTIES LABELS unit)
