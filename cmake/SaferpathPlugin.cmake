# saferpath_add_plugin(<target> SOURCES <src>... [LINK <lib>...] [NO_INSTALL]
#                      [OUTPUT_DIRECTORY <dir>])
#
# Builds a SaferPath plugin library: a MODULE linked to saferpath::core, with hidden
# visibility, the library's manifest compiled in, written to the plugin folder (the build
# tree's lib/saferpath/plugins unless OUTPUT_DIRECTORY says otherwise) and installed to
# <prefix>/lib/saferpath/plugins. Register each class with SAFERPATH_REGISTER_PLUGIN.
#
# Used in this tree and, through find_package(saferpath), by third-party plugin projects.

if(NOT DEFINED SAFERPATH_PLUGIN_MANIFEST_SOURCE)
  set(SAFERPATH_PLUGIN_MANIFEST_SOURCE
      ${CMAKE_CURRENT_LIST_DIR}/../framework/plugin_support/plugin_manifest.cpp)
endif()

function(saferpath_add_plugin target)
  cmake_parse_arguments(ARG "NO_INSTALL" "OUTPUT_DIRECTORY" "SOURCES;LINK" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "saferpath_add_plugin(${target}): SOURCES is required")
  endif()
  add_library(${target} MODULE ${ARG_SOURCES} ${SAFERPATH_PLUGIN_MANIFEST_SOURCE})
  target_link_libraries(${target} PRIVATE saferpath::core ${ARG_LINK})
  if(TARGET saferpath_warnings)
    target_link_libraries(${target} PRIVATE saferpath_warnings)
  endif()
  if(ARG_OUTPUT_DIRECTORY)
    set(out ${ARG_OUTPUT_DIRECTORY})
  elseif(DEFINED SAFERPATH_BUILD_PLUGIN_DIR)
    set(out ${SAFERPATH_BUILD_PLUGIN_DIR})
  else()
    set(out ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    OUTPUT_NAME ${target}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${out}
    INSTALL_RPATH "$ORIGIN/../..")
  if(NOT ARG_NO_INSTALL)
    if(NOT DEFINED SAFERPATH_PLUGIN_INSTALL_DIR)
      include(GNUInstallDirs)
      set(SAFERPATH_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/saferpath/plugins)
    endif()
    install(TARGETS ${target} LIBRARY DESTINATION ${SAFERPATH_PLUGIN_INSTALL_DIR})
  endif()
endfunction()
