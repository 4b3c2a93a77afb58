add_executable(cganrrt
  datagen_command.cpp
  main.cpp
  makemap_command.cpp
  plan_command.cpp
  point_arg.cpp
  progress.cpp
  report.cpp
)
target_link_libraries(cganrrt PRIVATE cganrrt::datagen CLI11::CLI11 spdlog::spdlog
                                      nlohmann_json::nlohmann_json)
cganrrt_set_warnings(cganrrt)
