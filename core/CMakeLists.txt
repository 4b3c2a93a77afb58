add_library(cganrrt_core
  src/config.cpp
  src/distances.cpp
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
cganrrt_module(cganrrt_core core)
target_link_libraries(cganrrt_core PRIVATE opencv_core opencv_imgproc opencv_imgcodecs yaml-cpp)
