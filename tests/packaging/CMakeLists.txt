# the install rules and the .deb (cmake/BondsimInstall.cmake, cmake/BondsimPackage.cmake)
set(package_dir ${PROJECT_BINARY_DIR}/package-test)
add_test(NAME deb_package_build
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DOUT=${package_dir}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/build_package.cmake)
bondsim_test_timeout(package_timeout 600)
set_tests_properties(deb_package_build PROPERTIES LABELS e2e FIXTURES_SETUP deb_package
                     TIMEOUT ${package_timeout})

bondsim_add_gtest(deb_package_test
  SOURCES deb_package_test.cpp
  LIBS bondsim_modeller_app bondsim_test_support
  LABELS e2e
  FIXTURES_REQUIRED deb_package)
target_compile_definitions(deb_package_test PRIVATE
  PACKAGE_DIR="${package_dir}"
  DESKTOP_DIR="${PROJECT_SOURCE_DIR}/packaging/linux")

# the desktop files of the source tree, without a package: desktop-file-validate prints
# nothing (no error, warning or hint) for each
add_test(NAME desktop_files_valid
  COMMAND bash -c "out=$(desktop-file-validate \"$0\" \"$1\" 2>&1) && test -z \"$out\" || { echo \"$out\"; exit 1; }"
          ${PROJECT_SOURCE_DIR}/packaging/linux/bondsim.desktop
          ${PROJECT_SOURCE_DIR}/packaging/linux/bondsim3d.desktop)
set_tests_properties(desktop_files_valid PROPERTIES LABELS unit)
