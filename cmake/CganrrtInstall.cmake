# Install rules and the CMake package. `cmake --install build --prefix P` installs:
#   P/include/cganrrt/...               every module's public headers
#   P/lib/libcganrrt_*.so               the libraries (with the package in P/lib/cmake/cganrrt)
#                                       and the plugins opened on first use (core::plugin_symbol)
#   P/bin/cganrrt, cganrrt-bench-*      the binaries
#   P/share/cganrrt/models/default/     the bundled model, found relative to the libraries
#   P/share/cganrrt/models/car/         the bundled car model, when models/car holds one
include(CMakePackageConfigHelpers)

set(CGANRRT_OMPL_ADAPTOR_BUILT OFF)
if(TARGET cganrrt_ompl_adaptor)
  set(CGANRRT_OMPL_ADAPTOR_BUILT ON)
endif()

set(CGANRRT_MODEL_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/cganrrt/models/default)
set(CGANRRT_PACKAGE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/cganrrt)
set(CGANRRT_MODEL_FILES
  ${PROJECT_SOURCE_DIR}/models/default/gen.pt
  ${PROJECT_SOURCE_DIR}/models/default/config.yaml
  ${PROJECT_SOURCE_DIR}/models/default/README.md)

# The build tree gets the same share/ layout, so built and installed binaries find the model alike.
foreach(file IN LISTS CGANRRT_MODEL_FILES)
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${PROJECT_BINARY_DIR}/${CGANRRT_MODEL_INSTALL_DIR}/${name} COPYONLY)
endforeach()
# The car model (guided::default_model_path(true)), the same way, once one is bundled.
set(CGANRRT_CAR_MODEL_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/cganrrt/models/car)
set(CGANRRT_CAR_MODEL_FILES)
if(EXISTS ${PROJECT_SOURCE_DIR}/models/car/gen.pt)
  file(GLOB CGANRRT_CAR_MODEL_FILES ${PROJECT_SOURCE_DIR}/models/car/*.pt
       ${PROJECT_SOURCE_DIR}/models/car/*.yaml ${PROJECT_SOURCE_DIR}/models/car/README.md)
endif()
foreach(file IN LISTS CGANRRT_CAR_MODEL_FILES)
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${PROJECT_BINARY_DIR}/${CGANRRT_CAR_MODEL_INSTALL_DIR}/${name} COPYONLY)
endforeach()

# The umbrella target cganrrt::cganrrt: every library that was built.
get_property(cganrrt_modules GLOBAL PROPERTY CGANRRT_MODULES)
add_library(cganrrt_umbrella INTERFACE)
set_target_properties(cganrrt_umbrella PROPERTIES EXPORT_NAME cganrrt)
target_link_libraries(cganrrt_umbrella INTERFACE ${cganrrt_modules})
add_library(cganrrt::cganrrt ALIAS cganrrt_umbrella)

install(TARGETS ${cganrrt_modules} cganrrt_umbrella EXPORT cganrrtTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
get_property(cganrrt_plugins GLOBAL PROPERTY CGANRRT_PLUGINS)
install(TARGETS ${cganrrt_plugins} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
get_property(cganrrt_header_dirs GLOBAL PROPERTY CGANRRT_HEADER_DIRS)
foreach(dir IN LISTS cganrrt_header_dirs)
  install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
foreach(app cganrrt cganrrt-bench-ompl cganrrt-bench-inference cganrrt-bench-guidance
            cganrrt-bench-exact)
  if(TARGET ${app})
    install(TARGETS ${app} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()
install(FILES ${CGANRRT_MODEL_FILES} DESTINATION ${CGANRRT_MODEL_INSTALL_DIR})
if(CGANRRT_CAR_MODEL_FILES)
  install(FILES ${CGANRRT_CAR_MODEL_FILES} DESTINATION ${CGANRRT_CAR_MODEL_INSTALL_DIR})
endif()

install(EXPORT cganrrtTargets NAMESPACE cganrrt:: DESTINATION ${CGANRRT_PACKAGE_INSTALL_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/cganrrtConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cganrrtConfig.cmake
  INSTALL_DESTINATION ${CGANRRT_PACKAGE_INSTALL_DIR}
  PATH_VARS CGANRRT_MODEL_INSTALL_DIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cganrrtConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cganrrtConfig.cmake
              ${PROJECT_BINARY_DIR}/cganrrtConfigVersion.cmake
        DESTINATION ${CGANRRT_PACKAGE_INSTALL_DIR})
