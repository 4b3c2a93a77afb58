# End-to-end checks through the cganrrt binary.
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/../data)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${OUT})

# cganrrt_cli_test(<name> <exit code> <regex> <args...>)
function(cganrrt_cli_test name rc regex)
  add_test(NAME cli.${name} COMMAND ${EXPECT} ${rc} ${regex} $<TARGET_FILE:cganrrt> ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS integration)
endfunction()

cganrrt_cli_test(plan_png 0 "solved"
  plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --json ${OUT}/png.json --image ${OUT}/png.png)
cganrrt_cli_test(plan_ros 0 "solved"
  plan --map ${DATA}/ros/map.yaml --start 8,32 --goal 56,32 --planner rrt)
cganrrt_cli_test(plan_movingai 0 "solved"
  plan --map ${DATA}/small.map --start 2,2 --goal 28,14 --stop-within 5)
add_test(NAME cli.json_keys
  COMMAND sh -c "$<TARGET_FILE:cganrrt> plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --seed 4 --iterations 5000 --json ${OUT}/keys.json && python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_plan_json.py ${OUT}/keys.json")
set_tests_properties(cli.json_keys PROPERTIES LABELS integration PASS_REGULAR_EXPRESSION "\nok\n")
cganrrt_cli_test(start_in_obstacle 1 "--start 32,32 lies inside an obstacle"
  plan --map ${DATA}/wall.png --start 32,32 --goal 56,32)
cganrrt_cli_test(goal_outside 1 "--goal 99,3 is outside the 64x64 map"
  plan --map ${DATA}/wall.png --start 8,32 --goal 99,3)
cganrrt_cli_test(start_malformed 1 "--start: expected X,Y"
  plan --map ${DATA}/wall.png --start 8 --goal 56,32)
cganrrt_cli_test(start_nan 1 "--start: expected X,Y with two finite numbers"
  plan --map ${DATA}/wall.png --start nan,3 --goal 56,32)
cganrrt_cli_test(unreachable 1 "cannot be reached"
  plan --map ${DATA}/enclosed.png --start 4,4 --goal 40,40)
cganrrt_cli_test(missing_map 1 "no such file"
  plan --map ${DATA}/nothere.png --start 4,4 --goal 40,40)
cganrrt_cli_test(not_an_image 1 "not a readable image"
  plan --map ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt --start 4,4 --goal 40,40)
cganrrt_cli_test(bad_planner 1 "--planner: expected one of rrt, rrtstar"
  plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --planner astar)
cganrrt_cli_test(config_typo 1 "planner.step_sise: unknown key .did you mean 'step_size'"
  plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --config ${DATA}/typo.yaml)
cganrrt_cli_test(unwritable_output 1 "cannot write: directory '/nonexistent' does not exist"
  plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --json /nonexistent/x.json)
cganrrt_cli_test(budget_without_solution 3 "timeout"
  plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --iterations 3)
