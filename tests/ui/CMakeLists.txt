bondsim_add_qtest(ui_vtk_widget_test
  SOURCES vtk_widget_test.cpp
  LIBS bondsim::ui bondsim::render
  LABELS render)

bondsim_add_gtest(ui_plot_image_test
  SOURCES plot_image_test.cpp
  LIBS bondsim::ui
  LABELS unit)

# the plots' pieces without a window: one y axis per unit, the hover read-out
bondsim_add_gtest(ui_plot_axes_test
  SOURCES plot_axes_test.cpp plot_ranges_test.cpp plot_readout_test.cpp
  LIBS bondsim::ui
  LABELS unit)
