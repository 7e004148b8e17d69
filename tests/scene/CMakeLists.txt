# unit tests of the scene library and the Robotino model files
bondsim_add_gtest(scene_tests
  SOURCES
    element_test.cpp
    xml_reader_test.cpp
    xml_writer_test.cpp
    malformed_test.cpp
    values_test.cpp
    schema_test.cpp
    stl_mesh_test.cpp
    scene_loader_test.cpp
    kinematics_test.cpp
    robotino_model_test.cpp
    model_ids_test.cpp
    body_mesh_test.cpp
    urdf_import_test.cpp
  LIBS bondsim::scene bondsim_test_support
  LABELS unit)

# the checked-in Robotino parts and scene files are what the generator writes
if(TARGET robotino_parts OR EXISTS ${PROJECT_SOURCE_DIR}/models/CMakeLists.txt)
  add_test(NAME RobotinoParts.GeneratedFilesAreUpToDate
           COMMAND robotino_parts ${PROJECT_SOURCE_DIR}/models/robotino --check)
  set_tests_properties(RobotinoParts.GeneratedFilesAreUpToDate PROPERTIES LABELS unit)
endif()
