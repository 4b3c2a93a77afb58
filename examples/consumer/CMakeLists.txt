# A program of its own that uses an installed cganrrt:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build build-consumer && build-consumer/guided_plan maps/example.png 12,12 244,244
cmake_minimum_required(VERSION 3.22)
project(cganrrt_consumer LANGUAGES CXX)

find_package(cganrrt 0.1 CONFIG REQUIRED)

add_executable(guided_plan guided_plan.cpp)
target_link_libraries(guided_plan PRIVATE cganrrt::guided)

# A car through the planner library alone:
#   build-consumer/car_plan maps/example.png 12,12,0 244,244,90
add_executable(car_plan car_plan.cpp)
target_link_libraries(car_plan PRIVATE cganrrt::planner)
