# Dataset scoring: the connectivity test and the region scores over a dataset's splits, for
# cganrrt eval and calibrate and for Python.
add_library(cganrrt_evaluation
  src/calibrate.cpp
  src/evaluate.cpp
  src/region_scoring.cpp
)
cganrrt_module(cganrrt_evaluation evaluation)
target_link_libraries(cganrrt_evaluation PUBLIC cganrrt::guided cganrrt::datagen
                                                nlohmann_json::nlohmann_json)
