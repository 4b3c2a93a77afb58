# cganrrt_module(<target> <name>): the common set-up of one cganrrt library. It becomes
# cganrrt::<name> in the build tree and in the installed package, takes its public headers from
# include/ next to its CMakeLists.txt (installed to <prefix>/include), gets the project's warnings,
# and joins the export set that cmake/CganrrtInstall.cmake installs.
function(cganrrt_module target name)
  add_library(cganrrt::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_17)
  cganrrt_set_warnings(${target})
  set_property(GLOBAL APPEND PROPERTY CGANRRT_MODULES ${target})
  set_property(GLOBAL APPEND PROPERTY CGANRRT_HEADER_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include)
endfunction()
