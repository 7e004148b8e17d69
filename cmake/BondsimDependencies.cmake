# third-party packages, all from Debian (see scripts/packages.txt)

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(pugixml REQUIRED)
# Debian's URDF parser (liburdfdom-dev), used privately by libs/scene's URDF import
find_package(urdfdom REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(SUNDIALS 6 REQUIRED)

# name the VTK components: a bare find_package(VTK) drags in Debian's Qt 5 modules
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonColor CommonDataModel CommonTransforms
  FiltersSources FiltersCore FiltersGeneral FiltersModeling
  IOGeometry IOImage
  InteractionStyle InteractionWidgets
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Charts Svg PrintSupport Test)

find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)
# Graphviz (libgraphviz-dev): the dot layout behind Model > Arrange, private to libs/diagram
pkg_check_modules(GRAPHVIZ REQUIRED IMPORTED_TARGET libgvc libcgraph)
