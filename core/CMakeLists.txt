add_library(cganrrt_core
  src/config.cpp
  src/error.cpp
  src/files.cpp
  src/geometry.cpp
  src/image.cpp
  src/map_io.cpp
  src/memory.cpp
  src/occupancy.cpp
  src/render.cpp
  src/rng.cpp
)
add_library(cganrrt::core ALIAS cganrrt_core)
target_include_directories(cganrrt_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cganrrt_core PRIVATE opencv_core opencv_imgproc opencv_imgcodecs yaml-cpp)
target_compile_features(cganrrt_core PUBLIC cxx_std_17)
cganrrt_set_warnings(cganrrt_core)
