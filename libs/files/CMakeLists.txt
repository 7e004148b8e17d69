# files: writing outputs safely (the one atomic writer, and which paths may be replaced)
bondsim_add_library(files
  SOURCES
    src/file_error.cpp
    src/output_path.cpp
    src/atomic_file.cpp)
