add_library(cganrrt_planner
  src/optimum.cpp
  src/point_index.cpp
  src/sampler.cpp
  src/termination.cpp
  src/tree.cpp
  src/tree_planner.cpp
)
add_library(cganrrt::planner ALIAS cganrrt_planner)
target_include_directories(cganrrt_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cganrrt_planner PUBLIC cganrrt::core)
cganrrt_set_warnings(cganrrt_planner)
