# Guided planning, the method itself: region sources (the generator, the classical corridor, a
# file), the region-to-sampler step (model view, growth, bridge) and the guided planner loop.
# The generator is reached through gan::torch_backend(), a plugin opened when a model is first
# used, so this library does not link LibTorch.
add_library(cganrrt_guided
  src/cgan_source.cpp
  src/corridor.cpp
  src/default_model.cpp
  src/field_names.cpp
  src/guidance_file.cpp
  src/guided_planner.cpp
  src/model_view.cpp
  src/plan_checks.cpp
  src/plan_report.cpp
  src/plan_robot.cpp
  src/plan_request.cpp
  src/region.cpp
  src/sources.cpp
)
cganrrt_module(cganrrt_guided guided)
target_link_libraries(cganrrt_guided PUBLIC cganrrt::planner cganrrt::gan_metrics
                                      PRIVATE Threads::Threads nlohmann_json::nlohmann_json)
