# The conditional GAN (LibTorch). Only this module and the apps that train or predict see torch.
add_library(cganrrt_gan
  src/metrics.cpp
  src/networks.cpp
  src/predictor.cpp
  src/tensor_image.cpp
  src/torchscript.cpp
  src/trainer.cpp
)
add_library(cganrrt::gan ALIAS cganrrt_gan)
target_include_directories(cganrrt_gan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cganrrt_gan PUBLIC cganrrt::core ${TORCH_LIBRARIES} PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(cganrrt_gan PRIVATE -Wno-unused-parameter)
cganrrt_set_warnings(cganrrt_gan)
