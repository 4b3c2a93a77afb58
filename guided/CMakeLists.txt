# Guided planning, the method itself: region sources (the generator, the classical corridor, a
# file), the region-to-sampler step (model view, growth, bridge) and the guided planner loop.
# Torch stays behind cgan_source.cpp; without LibTorch the generator source says it is missing.
add_library(cganrrt_guided
  src/corridor.cpp
  src/default_model.cpp
  src/guidance_file.cpp
  src/guided_planner.cpp
  src/model_view.cpp
  src/plan_request.cpp
  src/region.cpp
  src/sources.cpp
)
cganrrt_module(cganrrt_guided guided)
target_link_libraries(cganrrt_guided PUBLIC cganrrt::planner cganrrt::gan_metrics
                                      PRIVATE Threads::Threads nlohmann_json::nlohmann_json
                                              ${CMAKE_DL_LIBS})
if(CGANRRT_WITH_TORCH)
  target_sources(cganrrt_guided PRIVATE src/cgan_source.cpp)
  target_link_libraries(cganrrt_guided PRIVATE cganrrt::gan)
else()
  target_sources(cganrrt_guided PRIVATE src/cgan_source_unavailable.cpp)
endif()
