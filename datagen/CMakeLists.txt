add_library(cganrrt_datagen
  src/dataset.cpp
  src/dataset_config.cpp
  src/dataset_reader.cpp
  src/dataset_robot.cpp
  src/families.cpp
  src/manifest.cpp
  src/problem.cpp
  src/sample.cpp
)
cganrrt_module(cganrrt_datagen datagen)
target_link_libraries(cganrrt_datagen PUBLIC cganrrt::planner PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
