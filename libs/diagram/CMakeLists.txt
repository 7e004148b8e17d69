# diagram geometry (symbols, port anchors, label boxes) and automatic layout with Graphviz
bondsim_add_library(diagram
  SOURCES
    src/geometry.cpp
    src/component_ports.cpp
    src/free_spot.cpp
    src/graphviz_graph.cpp
    src/arrange.cpp
  PUBLIC_DEPS bondsim::bondgraph
  PRIVATE_DEPS PkgConfig::GRAPHVIZ)
