# The conditional GAN (LibTorch). Only this module and the apps that train or predict see torch.
# The colour filter, region scores, model-config checks and the Backend interface need no torch:
# a library of their own, which the planners and front ends link. The Backend is the
# cganrrt_gan_backend plugin below, opened on first use (backend.hpp).
add_library(cganrrt_gan_metrics src/backend_loader.cpp src/distributed_env.cpp src/metrics.cpp
                                src/model_config.cpp src/targets.cpp src/input_channels.cpp)
cganrrt_module(cganrrt_gan_metrics gan_metrics)
target_link_libraries(cganrrt_gan_metrics PUBLIC cganrrt::core
                      PRIVATE opencv_core opencv_imgproc nlohmann_json::nlohmann_json)
if(CGANRRT_WITH_TORCH)
  target_compile_definitions(cganrrt_gan_metrics PRIVATE CGANRRT_WITH_TORCH)
endif()

if(NOT CGANRRT_WITH_TORCH)
  return()
endif()

add_library(cganrrt_gan
  src/checkpoint.cpp
  src/communicator.cpp
  src/gan_step.cpp
  src/loss_history.cpp
  src/losses.cpp
  src/networks.cpp
  src/pair_loader.cpp
  src/predictor.cpp
  src/tensor_image.cpp
  src/threads.cpp
  src/torchscript.cpp
  src/trainer.cpp
  src/training_images.cpp
)
cganrrt_module(cganrrt_gan gan)
find_package(ZLIB REQUIRED)  # the weights' checksum (zlib comes with libpng and LibTorch)
target_link_libraries(cganrrt_gan PUBLIC cganrrt::gan_metrics ${TORCH_LIBRARIES}
                      PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_compile_options(cganrrt_gan PRIVATE -Wno-unused-parameter)
# c10d's Gloo process group (compiled into Debian's LibTorch; headers from libgloo-dev).
target_compile_definitions(cganrrt_gan PRIVATE USE_C10D_GLOO USE_DISTRIBUTED)

add_library(cganrrt_gan_backend MODULE src/backend.cpp)
target_link_libraries(cganrrt_gan_backend PRIVATE cganrrt::gan)
cganrrt_set_warnings(cganrrt_gan_backend)
set_property(GLOBAL APPEND PROPERTY CGANRRT_PLUGINS cganrrt_gan_backend)
