# shared Qt widgets: the Qt 6 VTK widget (and later the plots)
set(CMAKE_AUTOMOC ON)
bondsim_add_library(ui
  SOURCES
    src/surface_format.cpp
    src/vtk_widget.cpp
    src/plot_style.cpp
    src/plot_image.cpp
    src/plot_axes.cpp
    src/plot_csv.cpp
    src/plot_hover.cpp
    src/plot_markers.cpp
    src/plot_legend.cpp
    src/plot_ranges.cpp
    src/plot_readout.cpp
    src/plot_widget.cpp
    src/widget_export.cpp
    src/recent_files.cpp
    include/bondsim/ui/plot_widget.h
    include/bondsim/ui/plot_marker.h
    include/bondsim/ui/vtk_widget.h
  PUBLIC_DEPS Qt6::Widgets Qt6::OpenGLWidgets Qt6::OpenGL ${VTK_LIBRARIES}
  PRIVATE_DEPS bondsim::render bondsim::files)
vtk_module_autoinit(TARGETS bondsim_ui MODULES ${VTK_LIBRARIES})
# qt's "#warning ... not compatible with GLEW" cannot be silenced by a pragma in gcc 12
set_source_files_properties(src/vtk_widget.cpp PROPERTIES COMPILE_OPTIONS -Wno-cpp)
# the live plot widget of the modeller
target_link_libraries(bondsim_ui PUBLIC Qt6::Charts PRIVATE Qt6::Svg)
bondsim_keep_gl_driver_loaded(bondsim_ui)
