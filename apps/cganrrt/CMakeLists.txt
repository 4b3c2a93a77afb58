add_executable(cganrrt
  bench_command.cpp
  calibrate_command.cpp
  datagen_command.cpp
  eval_command.cpp
  interrupt.cpp
  main.cpp
  makemap_command.cpp
  plan_command.cpp
  plan_picture.cpp
  point_arg.cpp
  progress.cpp
  report.cpp
  train_command.cpp
)
target_link_libraries(cganrrt PRIVATE cganrrt::datagen cganrrt::guided cganrrt::evaluation CLI11::CLI11 spdlog::spdlog
                                      nlohmann_json::nlohmann_json)
cganrrt_set_warnings(cganrrt)
target_compile_definitions(cganrrt PRIVATE CGANRRT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The plugins it opens on first use (the LibTorch backend, OpenCV's codecs).
get_property(cganrrt_plugins GLOBAL PROPERTY CGANRRT_PLUGINS)
add_dependencies(cganrrt ${cganrrt_plugins})
