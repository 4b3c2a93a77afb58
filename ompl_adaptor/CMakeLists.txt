# cganrrt inside OMPL (built when OMPL is found): a space for a cganrrt map with the exact motion
# validator, a car's space with the footprint check, a region as OMPL state and informed
# samplers, and OMPL's car words as cganrrt curves.
add_library(cganrrt_ompl_adaptor src/car_curves.cpp src/car_space.cpp src/ompl_adaptor.cpp)
cganrrt_module(cganrrt_ompl_adaptor ompl_adaptor)
target_include_directories(cganrrt_ompl_adaptor SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(cganrrt_ompl_adaptor PUBLIC cganrrt::planner ${OMPL_LIBRARIES})
