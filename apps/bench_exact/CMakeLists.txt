add_executable(cganrrt-bench-exact bench_exact.cpp)
target_link_libraries(cganrrt-bench-exact PRIVATE cganrrt::planner CLI11::CLI11 spdlog::spdlog)
cganrrt_set_warnings(cganrrt-bench-exact)
