# Install rules: `cmake --install` lays out a Linux desktop program under the prefix
#   bin/                       bondsim, bondsim-cli, bondsim3d
#   lib/<multiarch>/bondsim/   libbondsim_cli_plot.so, the CLI's plot module (Qt Gui)
#   share/bondsim/models/      the model library, the examples and the Robotino
#   share/doc/bondsim/         README.md and docs/
#   share/applications/        a .desktop file for each GUI program
#   share/icons/hicolor/       their icons
#   share/mime/packages/       the file types .bgm, .bgc and the scene XML (by root element)
#   share/man/man1/            man pages made from each program's --help at build time
# The installed modeller finds share/bondsim/models/library from its own bin/
# (apps/bondsim/src/library_folder.h).
include(GNUInstallDirs)
# install and cpack take what the build made; they do not build `all` first (ctest runs
# cpack in tests/packaging after the build)
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

install(TARGETS bondsim bondsim-cli bondsim3d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# the CLI's plot module, loaded by bondsim-cli only when it draws a PNG
install(TARGETS bondsim_cli_plot LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/bondsim)

set(BONDSIM_SHARE ${CMAKE_INSTALL_DATADIR}/bondsim)
install(DIRECTORY models/library models/examples DESTINATION ${BONDSIM_SHARE}/models)
# the Robotino without the generator of its parts (a build-time tool)
install(DIRECTORY models/robotino DESTINATION ${BONDSIM_SHARE}/models
        PATTERN generator EXCLUDE)

install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(desktop ${PROJECT_SOURCE_DIR}/packaging/linux)
install(FILES ${desktop}/bondsim.desktop ${desktop}/bondsim3d.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${desktop}/bondsim.svg ${desktop}/bondsim3d.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${desktop}/bondsim-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME bondsim.xml)

# man pages: help2man runs each program's --help and --version; the GUI programs
# run on Qt's offscreen platform, so no display is needed
find_program(HELP2MAN help2man)
if(HELP2MAN)
  set(man_dir ${PROJECT_BINARY_DIR}/man)
  set(pages)
  foreach(entry "bondsim|the BondSim bond-graph modeller"
                "bondsim-cli|run BondSim bond-graph models without a window"
                "bondsim3d|the BondSim 3D scene viewer and editor")
    string(REPLACE "|" ";" entry "${entry}")
    list(GET entry 0 program)
    list(GET entry 1 summary)
    set(page ${man_dir}/${program}.1)
    add_custom_command(OUTPUT ${page}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${man_dir}
      COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen
              ${HELP2MAN} --no-info --no-discard-stderr --name=${summary}
              --output=${page} $<TARGET_FILE:${program}>
      DEPENDS ${program}
      COMMENT "help2man: ${program}.1"
      VERBATIM)
    list(APPEND pages ${page})
  endforeach()
  add_custom_target(bondsim_man_pages ALL DEPENDS ${pages})
  install(FILES ${pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(WARNING "help2man not found: no man pages (bash scripts/install-deps.sh installs it)")
endif()
