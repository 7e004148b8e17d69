# the layers, bottom up: files (safe output writing) under everything; expr -> bondgraph -> dae;
# diagram (layout, over bondgraph); scene -> render; ipc; ui on top
foreach(lib files expr bondgraph diagram dae scene ipc render ui)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt)
    add_subdirectory(${lib})
  endif()
endforeach()
