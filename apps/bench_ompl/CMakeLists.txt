add_executable(cganrrt-bench-ompl bench_ompl.cpp)
target_link_libraries(cganrrt-bench-ompl PRIVATE cganrrt::ompl_adaptor cganrrt::guided
                                                 cganrrt::datagen CLI11::CLI11 spdlog::spdlog)
cganrrt_set_warnings(cganrrt-bench-ompl)
