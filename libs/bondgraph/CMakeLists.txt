# the bond-graph model: components, named ports, hierarchy and the file format
bondsim_add_library(bondgraph
  SOURCES
    src/port.cpp
    src/connection_rules.cpp
    src/element_kind.cpp
    src/model.cpp
    src/end_point_text.cpp
    src/number_text.cpp
    src/xml_source.cpp
    src/xml_writer.cpp
    src/name_index.cpp
    src/port_reader.cpp
    src/component_reader.cpp
    src/document_reader.cpp
    src/document_check.cpp
    src/model_reader.cpp
    src/model_writer.cpp
    src/model_compare.cpp
    src/library.cpp
    src/reference_check.cpp
    src/trace_colour.cpp
    src/property_words.cpp
  PRIVATE_DEPS bondsim::expr bondsim::files pugixml::pugixml)
