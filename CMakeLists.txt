cmake_minimum_required(VERSION 3.22)
project(cganrrt VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CGANRRT_WITH_TORCH "Build the GAN module and everything that needs LibTorch" ON)
option(CGANRRT_WITH_OMPL "Build the OMPL comparison benchmark when libompl-dev is present" ON)
option(CGANRRT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CGANRRT_WITH_PYTHON "Build the Python module (pybind11) when pybind11 is present" ON)
# Shared by default: the installed libraries find the bundled model next to themselves, and the
# Python module and the binaries share one copy of the code.
option(BUILD_SHARED_LIBS "Build cganrrt's libraries as shared objects" ON)
option(CGANRRT_FUZZ "Build the libFuzzer harnesses of tests/fuzz (needs clang)" OFF)
set(CGANRRT_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")

if(CGANRRT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CGANRRT_FUZZ needs clang (libFuzzer): configure with "
                        "-DCMAKE_CXX_COMPILER=clang++ or the 'fuzz' preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
  if(NOT CGANRRT_SANITIZE)
    set(CGANRRT_SANITIZE "address,undefined")
  endif()
endif()
if(CGANRRT_SANITIZE)
  # Any report fails the run: no recovery, and frames kept for readable stacks.
  add_compile_options(-fsanitize=${CGANRRT_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${CGANRRT_SANITIZE})
endif()

include(GNUInstallDirs)
# Installed binaries find the installed libraries (P/bin -> P/lib); libraries find each other.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN")
# ... and a LibTorch outside the system paths (-DTorch_DIR=...).
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(BUILD_SHARED_LIBS)
  # Calls inside one library may be inlined as in a static build (no symbol interposition).
  add_compile_options(-fno-semantic-interposition)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(CganrrtWarnings)
include(CganrrtModule)

find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

if(CGANRRT_WITH_OMPL)
  find_package(ompl QUIET)
endif()

if(CGANRRT_WITH_TORCH)
  find_package(Torch REQUIRED)
  # A CUDA LibTorch release: -DTorch_DIR=/path/to/libtorch/share/cmake/Torch
  set(CMAKE_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${TORCH_CXX_FLAGS}")
endif()

add_subdirectory(core)
add_subdirectory(planner)
add_subdirectory(datagen)
add_subdirectory(gan)  # the torch-free metrics always; the networks with CGANRRT_WITH_TORCH
add_subdirectory(guided)
add_subdirectory(evaluation)  # dataset scoring over guided and datagen
if(ompl_FOUND OR OMPL_FOUND)
  add_subdirectory(ompl_adaptor)  # beside apps: cganrrt inside OMPL
endif()
add_subdirectory(apps)
if(CGANRRT_WITH_PYTHON AND NOT CGANRRT_SANITIZE)
  # Beside apps, over the same library API. Not with sanitizers: a Python interpreter cannot load
  # an instrumented module without preloading the sanitizer runtime.
  add_subdirectory(python)
endif()
include(CganrrtInstall)

if(CGANRRT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
