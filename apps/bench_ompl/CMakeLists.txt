add_executable(cganrrt-bench-ompl bench_ompl.cpp bench_maps.cpp car_bench.cpp ompl_runs.cpp)
target_link_libraries(cganrrt-bench-ompl PRIVATE cganrrt::ompl_adaptor cganrrt::guided
                                                 cganrrt::datagen CLI11::CLI11 spdlog::spdlog
                                                 nlohmann_json::nlohmann_json)
cganrrt_set_warnings(cganrrt-bench-ompl)
