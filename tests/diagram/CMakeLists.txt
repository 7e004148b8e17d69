# diagram geometry and the Graphviz layout
bondsim_add_gtest(diagram_test
  SOURCES geometry_test.cpp arrange_test.cpp free_spot_test.cpp
  LIBS bondsim::diagram bondsim::bondgraph bondsim_test_support
  LABELS unit)
