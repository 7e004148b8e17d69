# scene: the XML element tree, schema, project resolution, kinematics and STL reading
bondsim_add_library(scene
  SOURCES
    src/element.cpp
    src/scene_error.cpp
    src/xml_reader.cpp
    src/xml_writer.cpp
    src/geometry_types.cpp
    src/values.cpp
    src/colour_names.cpp
    src/attribute_spec.cpp
    src/schema.cpp
    src/schema_table.cpp
    src/document_validator.cpp
    src/stl_mesh.cpp
    src/stl_ascii.cpp
    src/scene_instance.cpp
    src/transform_math.cpp
    src/model_library.cpp
    src/instance_builder.cpp
    src/instance_leaves.cpp
    src/scene_loader.cpp
    src/kinematics.cpp
    src/model_ids.cpp
    src/body_mesh.cpp
  PRIVATE_DEPS bondsim::files pugixml::pugixml Eigen3::Eigen)
