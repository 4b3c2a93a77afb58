add_library(cganrrt_planner
  src/optimum.cpp
  src/point_index.cpp
  src/sampler.cpp
  src/termination.cpp
  src/tree.cpp
  src/tree_planner.cpp
)
cganrrt_module(cganrrt_planner planner)
target_link_libraries(cganrrt_planner PUBLIC cganrrt::core)
