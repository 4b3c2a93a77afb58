add_library(cganrrt_core
  src/config.cpp
  src/distances.cpp
  src/error.cpp
  src/files.cpp
  src/geometry.cpp
  src/heading_bins.cpp
  src/image.cpp
  src/map_io.cpp
  src/memory.cpp
  src/occupancy.cpp
  src/netpbm_codec.cpp
  src/plugin.cpp
  src/png_codec.cpp
  src/render.cpp
  src/rng.cpp
  src/stats.cpp
)
cganrrt_module(cganrrt_core core)
find_package(PNG REQUIRED)
target_link_libraries(cganrrt_core PRIVATE opencv_core opencv_imgproc PNG::PNG yaml-cpp
                                           ${CMAKE_DL_LIBS})

# JPEG and BMP images: OpenCV's imgcodecs, opened on first use (src/codecs.hpp), since
# loading it costs about 0.1 s at every start.
add_library(cganrrt_opencv_codecs MODULE src/opencv_codecs.cpp)
target_link_libraries(cganrrt_opencv_codecs PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
cganrrt_set_warnings(cganrrt_opencv_codecs)
set_property(GLOBAL APPEND PROPERTY CGANRRT_PLUGINS cganrrt_opencv_codecs)
