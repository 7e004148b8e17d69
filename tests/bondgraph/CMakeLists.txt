bondsim_add_gtest(bondgraph_test
  SOURCES connection_rules_test.cpp
  LIBS bondsim::bondgraph
  LABELS unit)

# the file format: reading, writing, atomic saves, library lookup, the repository's models
bondsim_add_gtest(bondgraph_io_test
  SOURCES
    model_files_test.cpp
    malformed_test.cpp
    model_io_test.cpp
    end_point_text_test.cpp
    locale_test.cpp
    atomic_save_test.cpp
    library_test.cpp
    name_index_test.cpp
    trace_colour_test.cpp
    property_words_test.cpp
  LIBS bondsim::bondgraph bondsim_test_support
  LABELS unit)
# the reader's name index is a detail of the library, tested on its own
target_include_directories(bondgraph_io_test PRIVATE ${PROJECT_SOURCE_DIR}/libs/bondgraph/src)
