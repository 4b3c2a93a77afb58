add_executable(cganrrt-bench-ompl bench_ompl.cpp)
target_include_directories(cganrrt-bench-ompl SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(cganrrt-bench-ompl PRIVATE cganrrt::datagen ${OMPL_LIBRARIES} CLI11::CLI11
                                                 spdlog::spdlog)
cganrrt_set_warnings(cganrrt-bench-ompl)
