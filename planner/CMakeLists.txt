add_library(cganrrt_planner
  src/footprint.cpp
  src/heading_sampler.cpp
  src/hybrid_astar.cpp
  src/lattice.cpp
  src/mesh_search.cpp
  src/optimum.cpp
  src/path_check.cpp
  src/point_index.cpp
  src/run_record.cpp
  src/sampler.cpp
  src/space_tree.cpp
  src/state_space.cpp
  src/steering.cpp
  src/termination.cpp
  src/tree.cpp
  src/tree_planner.cpp
)
cganrrt_module(cganrrt_planner planner)
target_link_libraries(cganrrt_planner PUBLIC cganrrt::core nlohmann_json::nlohmann_json)
