# files: reading and writing files safely: the one atomic writer, which paths may be replaced,
# reads bounded in size, and line numbers that count every kind of line end
bondsim_add_library(files
  SOURCES
    src/file_error.cpp
    src/output_path.cpp
    src/atomic_file.cpp
    src/read_limited.cpp
    src/line_index.cpp)
