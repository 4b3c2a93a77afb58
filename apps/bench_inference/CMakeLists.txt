add_executable(cganrrt-bench-inference bench_inference.cpp)
target_link_libraries(cganrrt-bench-inference PRIVATE cganrrt::gan cganrrt::planner CLI11::CLI11
                                                      spdlog::spdlog)
target_compile_options(cganrrt-bench-inference PRIVATE -Wno-unused-parameter)
cganrrt_set_warnings(cganrrt-bench-inference)
