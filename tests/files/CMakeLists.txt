# the one atomic writer and the output path rules
bondsim_add_gtest(files_tests
  SOURCES output_path_test.cpp atomic_file_test.cpp read_limited_test.cpp
  LIBS bondsim::files
  LABELS unit)
