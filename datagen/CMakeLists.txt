add_library(cganrrt_datagen
  src/dataset.cpp
  src/dataset_reader.cpp
  src/families.cpp
  src/problem.cpp
)
add_library(cganrrt::datagen ALIAS cganrrt_datagen)
target_include_directories(cganrrt_datagen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cganrrt_datagen PUBLIC cganrrt::planner PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
cganrrt_set_warnings(cganrrt_datagen)
