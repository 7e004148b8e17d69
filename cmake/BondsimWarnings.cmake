# warning flags and sanitizers for the project's own targets

# bondsim_target_defaults(<target>): warnings (errors under BONDSIM_WERROR) and sanitizers
function(bondsim_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(BONDSIM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(BONDSIM_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  if(BONDSIM_FUZZ)
    # coverage for libFuzzer in every library; the fuzz targets add -fsanitize=fuzzer to link
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                                             -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# bondsim_add_library(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...]):
# a static library bondsim_<name> with the alias bondsim::<name> and headers under include/
function(bondsim_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS;PRIVATE_DEFS" ${ARGN})
  add_library(bondsim_${name} STATIC ${ARG_SOURCES})
  add_library(bondsim::${name} ALIAS bondsim_${name})
  target_include_directories(bondsim_${name}
    PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(bondsim_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  if(ARG_PRIVATE_DEFS)
    target_compile_definitions(bondsim_${name} PRIVATE ${ARG_PRIVATE_DEFS})
  endif()
  bondsim_target_defaults(bondsim_${name})
endfunction()

# bondsim_keep_gl_driver_loaded(<library>): under BONDSIM_SANITIZE, every program that links
# <library> keeps Mesa's GL driver loaded to its end, so LeakSanitizer still sees the driver's
# globals (tests/sanitizers/keep_gl_driver_loaded.cpp.in says why)
function(bondsim_keep_gl_driver_loaded library)
  if(NOT BONDSIM_SANITIZE)
    return()
  endif()
  find_file(BONDSIM_GL_DRIVER swrast_dri.so
    PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri /usr/lib/dri NO_DEFAULT_PATH)
  if(NOT BONDSIM_GL_DRIVER)
    message(WARNING "swrast_dri.so not found: LeakSanitizer may report Mesa's driver memory")
    return()
  endif()
  set(source ${PROJECT_BINARY_DIR}/sanitizers/keep_gl_driver_loaded.cpp)
  configure_file(${PROJECT_SOURCE_DIR}/tests/sanitizers/keep_gl_driver_loaded.cpp.in ${source} @ONLY)
  target_sources(${library} INTERFACE ${source})
endfunction()
