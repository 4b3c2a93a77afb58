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
cganrrt_cli_test(bad_planner 1 "--planner: expected one of rrt, rrtstar, informed-rrtstar"
  plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --planner astar)
cganrrt_cli_test(config_typo 1 "planner.step_sise: unknown key .did you mean 'step_size'"
  plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --config ${DATA}/typo.yaml)
cganrrt_cli_test(unwritable_output 1 "cannot write: directory '/nonexistent' does not exist"
  plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --json /nonexistent/x.json)
cganrrt_cli_test(budget_without_solution 3 "timeout"
  plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --iterations 3)

# datagen through the binary: a small run, a rerun that keeps everything, and bad input.
add_test(NAME cli.datagen_small
  COMMAND sh -c "rm -rf ${OUT}/ds && $<TARGET_FILE:cganrrt> datagen --maps 3 --out ${OUT}/ds --threads 2 && $<TARGET_FILE:cganrrt> datagen --maps 3 --out ${OUT}/ds 2>&1 | grep -q '0 new, 6 kept' && test $(wc -l < ${OUT}/ds/manifest.jsonl) -eq 6 && ls ${OUT}/ds/test_unseen/000005.png && echo datagen-ok")
set_tests_properties(cli.datagen_small PROPERTIES LABELS integration PASS_REGULAR_EXPRESSION "datagen-ok")
cganrrt_cli_test(datagen_bad_shard 1 "--shard: expected I/K"
  datagen --maps 3 --out ${OUT}/ds_bad --shard 3/2)
cganrrt_cli_test(datagen_config_typo 1 "families.maze.wal: unknown key .did you mean 'wall'"
  datagen --maps 3 --out ${OUT}/ds_typo --config ${DATA}/datagen_typo.yaml)
cganrrt_cli_test(datagen_impossible 1 "problem.min_distance: no two points"
  datagen --maps 3 --out ${OUT}/ds_imp --config ${DATA}/datagen_impossible.yaml)
cganrrt_cli_test(datagen_unwritable 1 "cannot create the output directory"
  datagen --maps 3 --out /proc/cganrrt/ds)
cganrrt_cli_test(datagen_merge_not_a_dataset 1 "no datagen.yaml"
  datagen --merge --out ${OUT}/not_a_dataset)

if(CGANRRT_WITH_TORCH)
  # datagen -> train -> gen.pt, through the binary.
  add_test(NAME cli.train_tiny
    COMMAND sh -c "rm -rf ${OUT}/ds64 ${OUT}/run64 && $<TARGET_FILE:cganrrt> datagen --config ${DATA}/datagen_64.yaml --out ${OUT}/ds64 && $<TARGET_FILE:cganrrt> train --config ${PROJECT_SOURCE_DIR}/configs/tiny.yaml --data ${OUT}/ds64 --out ${OUT}/run64 && test -s ${OUT}/run64/gen.pt && test $(wc -l < ${OUT}/run64/losses.csv) -eq 3 && echo train-ok")
  set_tests_properties(cli.train_tiny PROPERTIES LABELS integration PASS_REGULAR_EXPRESSION "train-ok"
                       FIXTURES_SETUP tiny_model)
  # Guided planning with the tiny model on a 64 px map (its prediction may be empty: then the
  # planner falls back to uniform sampling and says so).
  add_test(NAME cli.plan_cgan
    COMMAND sh -c "$<TARGET_FILE:cganrrt> plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --planner cgan-rrtstar --model ${OUT}/run64/gen.pt --iterations 3000 --json ${OUT}/cgan.json --heatmap ${OUT}/cgan_heat.png --image ${OUT}/cgan.png && grep -q inference_s ${OUT}/cgan.json && test -s ${OUT}/cgan_heat.png && echo cgan-ok")
  set_tests_properties(cli.plan_cgan PROPERTIES LABELS integration PASS_REGULAR_EXPRESSION "cgan-ok"
                       FIXTURES_REQUIRED tiny_model)
  cganrrt_cli_test(plan_cgan_wrong_size 1 "the model takes 64x64 maps"
    plan --map ${PROJECT_SOURCE_DIR}/maps/example.png --start 12,12 --goal 244,244 --planner cgan-rrtstar --model ${OUT}/run64/gen.pt)
  set_tests_properties(cli.plan_cgan_wrong_size PROPERTIES FIXTURES_REQUIRED tiny_model)
  cganrrt_cli_test(plan_cgan_foreign_model 1 "not a readable TorchScript model"
    plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --planner cgan-rrtstar --model ${DATA}/wall.png)
  cganrrt_cli_test(train_missing_data 1 "no training images"
    train --config ${PROJECT_SOURCE_DIR}/configs/tiny.yaml --data ${OUT}/nothing --out ${OUT}/run_nodata)
  cganrrt_cli_test(train_config_typo 1 "model.ngff: unknown key .did you mean 'ngf'"
    train --config ${DATA}/train_typo.yaml --out ${OUT}/run_typo)
  cganrrt_cli_test(train_bad_size 1 "model.image_size: must be divisible by 2.levels"
    train --config ${DATA}/train_bad_size.yaml --out ${OUT}/run_size)
  cganrrt_cli_test(train_resume_nothing 1 "nothing to resume"
    train --config ${PROJECT_SOURCE_DIR}/configs/tiny.yaml --data ${DATA} --out ${OUT}/run_none --resume)
endif()
