# CPack: `cpack -G DEB` in the build folder makes bondsim_<version>_<arch>.deb from the
# install rules (cmake/BondsimInstall.cmake). dpkg-shlibdeps turns the programs'
# shared libraries into the Debian runtime packages they come from.
set(CPACK_PACKAGE_NAME bondsim)
set(CPACK_PACKAGE_VENDOR "BondSim")
set(CPACK_PACKAGE_CONTACT "BondSim developers <bondsim@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "bond-graph modeller, headless runner and 3D mechanism viewer")
set(CPACK_PACKAGE_DESCRIPTION
    "BondSim draws hierarchical bond-graph models, compiles them into DAEs solved by\n"
    "SUNDIALS IDA (bondsim, bondsim-cli) and drives 3D scene trees of robots and\n"
    "objects in a viewer that records video (bondsim3d).")
string(JOIN " " CPACK_PACKAGE_DESCRIPTION ${CPACK_PACKAGE_DESCRIPTION})
set(CPACK_PACKAGE_INSTALL_DIRECTORY bondsim)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# the sweep engine and the software renderer of a machine without a GPU
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "parallel, libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "xvfb, ffmpeg")
set(CPACK_DEBIAN_COMPRESSION_TYPE gzip)
include(CPack)
