# Guided planning, the method itself: region sources (the generator, the classical corridor, a
# file), the region-to-sampler step (model view, growth, bridge) and the guided planner loop.
# Torch stays behind cgan_source.cpp; without LibTorch the generator source says it is missing.
add_library(cganrrt_guided
  src/corridor.cpp
  src/default_model.cpp
  src/guidance_file.cpp
  src/guided_planner.cpp
  src/model_view.cpp
  src/region.cpp
  src/sources.cpp
)
add_library(cganrrt::guided ALIAS cganrrt_guided)
target_include_directories(cganrrt_guided PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cganrrt_guided PUBLIC cganrrt::planner cganrrt::gan_metrics
                                      PRIVATE Threads::Threads)
target_compile_definitions(cganrrt_guided PRIVATE
  CGANRRT_DEFAULT_MODEL="${PROJECT_SOURCE_DIR}/models/default/gen.pt")
if(CGANRRT_WITH_TORCH)
  target_sources(cganrrt_guided PRIVATE src/cgan_source.cpp)
  target_link_libraries(cganrrt_guided PRIVATE cganrrt::gan)
else()
  target_sources(cganrrt_guided PRIVATE src/cgan_source_unavailable.cpp)
endif()
cganrrt_set_warnings(cganrrt_guided)
