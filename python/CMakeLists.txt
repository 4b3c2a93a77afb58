# The Python module `cganrrt` (pybind11), built into <build>/python/ so that
# PYTHONPATH=build/python python3 -c "import cganrrt" works, and installed by cmake --install.
# Debian's python3 is preferred (its numpy and matplotlib are the ones the tests use).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "pybind11 or the Python headers not found: the Python module is not built "
                 "(apt-get install pybind11-dev python3-dev)")
  return()
endif()

pybind11_add_module(cganrrt_python MODULE cganrrt_module.cpp)
set_target_properties(cganrrt_python PROPERTIES
  OUTPUT_NAME cganrrt
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(cganrrt_python PRIVATE cganrrt::guided cganrrt::evaluation cganrrt::core
                                             cganrrt::planner)
cganrrt_set_warnings(cganrrt_python)
get_property(cganrrt_plugins GLOBAL PROPERTY CGANRRT_PLUGINS)
add_dependencies(cganrrt_python ${cganrrt_plugins})

set(CGANRRT_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages
    CACHE STRING "Where cmake --install puts the Python module, below the prefix")
file(RELATIVE_PATH module_to_lib /${CGANRRT_PYTHON_INSTALL_DIR} /${CMAKE_INSTALL_LIBDIR})
set_target_properties(cganrrt_python PROPERTIES INSTALL_RPATH "$ORIGIN/${module_to_lib}")
install(TARGETS cganrrt_python LIBRARY DESTINATION ${CGANRRT_PYTHON_INSTALL_DIR})
set(CGANRRT_PYTHON_MODULE_BUILT ON PARENT_SCOPE)
set(CGANRRT_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
