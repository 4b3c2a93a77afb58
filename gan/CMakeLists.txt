# The conditional GAN (LibTorch). Only this module and the apps that train or predict see torch.
# The colour filter, region scores and model-config checks need no torch: a library of their own.
add_library(cganrrt_gan_metrics src/metrics.cpp src/model_config.cpp)
add_library(cganrrt::gan_metrics ALIAS cganrrt_gan_metrics)
target_include_directories(cganrrt_gan_metrics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cganrrt_gan_metrics PUBLIC cganrrt::core PRIVATE opencv_core opencv_imgproc)
cganrrt_set_warnings(cganrrt_gan_metrics)

if(NOT CGANRRT_WITH_TORCH)
  return()
endif()

add_library(cganrrt_gan
  src/networks.cpp
  src/predictor.cpp
  src/tensor_image.cpp
  src/threads.cpp
  src/torchscript.cpp
  src/trainer.cpp
)
add_library(cganrrt::gan ALIAS cganrrt_gan)
target_include_directories(cganrrt_gan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cganrrt_gan PUBLIC cganrrt::gan_metrics ${TORCH_LIBRARIES} PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(cganrrt_gan PRIVATE -Wno-unused-parameter)
cganrrt_set_warnings(cganrrt_gan)
