add_executable(cganrrt-bench-guidance bench_guidance.cpp)
target_link_libraries(cganrrt-bench-guidance PRIVATE cganrrt::guided cganrrt::datagen CLI11::CLI11
                                                     spdlog::spdlog)
cganrrt_set_warnings(cganrrt-bench-guidance)
