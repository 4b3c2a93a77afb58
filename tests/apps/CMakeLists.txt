# End-to-end checks through the cganrrt binary.
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/../data)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${OUT})
set(BAD ${DATA}/bad)
set(WALL --map ${DATA}/wall.png --start 8,32 --goal 56,32)

# cganrrt_cli_test(<name> <exit code> <regex> [ABSENT <path>] <args...>): the run must exit with
# <exit code>, print a line matching <regex>, and (with ABSENT) leave <path> nonexistent.
function(cganrrt_cli_test name rc regex)
  set(args ${ARGN})
  set(absent)
  list(GET args 0 first)
  if(first STREQUAL "ABSENT")
    list(GET args 1 path)
    set(absent --absent ${path})
    list(REMOVE_AT args 0 1)
  endif()
  add_test(NAME cli.${name}
           COMMAND ${EXPECT} ${absent} ${rc} ${regex} $<TARGET_FILE:cganrrt> ${args})
  set_tests_properties(cli.${name} PROPERTIES LABELS integration)
endfunction()

cganrrt_cli_test(plan_png 0 "solved"
  plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --iterations 20000 --json ${OUT}/png.json --image ${OUT}/png.png)
cganrrt_cli_test(plan_ros 0 "solved"
  plan --map ${DATA}/ros/map.yaml --start 8,32 --goal 56,32 --planner rrt --iterations 20000)
cganrrt_cli_test(plan_uniform_box 0 "solved"
  plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --seed 2 --iterations 20000 --uniform box)
cganrrt_cli_test(uniform_typo 1 "--uniform: expected one of free, box, got 'all'"
  plan ${WALL} --uniform all)
cganrrt_cli_test(plan_goal_bias 0 "solved"
  plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --goal-bias 0.05 --iterations 20000)
cganrrt_cli_test(plan_movingai 0 "solved"
  plan --map ${DATA}/small.map --start 2,2 --goal 28,14 --stop-within 5)
add_test(NAME cli.json_keys
  COMMAND sh -c "$<TARGET_FILE:cganrrt> plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --seed 4 --iterations 5000 --json ${OUT}/keys.json && python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_plan_json.py ${OUT}/keys.json")
set_tests_properties(cli.json_keys PROPERTIES LABELS integration PASS_REGULAR_EXPRESSION "\nok\n")
cganrrt_cli_test(start_in_obstacle 1 "start 32,32 lies inside an obstacle"
  ABSENT ${OUT}/obstacle.json
  plan --map ${DATA}/wall.png --start 32,32 --goal 56,32 --json ${OUT}/obstacle.json)
cganrrt_cli_test(goal_outside 1 "goal 99,3 is outside the 64x64 map"
  plan --map ${DATA}/wall.png --start 8,32 --goal 99,3)
cganrrt_cli_test(start_malformed 1 "--start: expected X,Y"
  plan --map ${DATA}/wall.png --start 8 --goal 56,32)
cganrrt_cli_test(start_nan 1 "--start: expected X,Y with two finite numbers"
  plan --map ${DATA}/wall.png --start nan,3 --goal 56,32)
cganrrt_cli_test(unreachable 1 "cannot be reached"
  ABSENT ${OUT}/unreachable.png
  plan --map ${DATA}/enclosed.png --start 4,4 --goal 40,40 --image ${OUT}/unreachable.png)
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
# --records: one cganrrt.sample/1 record per sample written (a resumed run writes those it made),
# the benchmark's too; scripts/report.py tabulates them.
if(CGANRRT_PYTHON_EXECUTABLE)
  add_test(NAME cli.datagen_records
    COMMAND sh -c "rm -rf ${OUT}/ds_records ${OUT}/ds_records*.jsonl && $<TARGET_FILE:cganrrt> datagen --maps 3 --out ${OUT}/ds_records --threads 2 --records ${OUT}/ds_records.jsonl && $<TARGET_FILE:cganrrt> datagen --maps 3 --out ${OUT}/ds_records --records ${OUT}/ds_records_again.jsonl && test ! -s ${OUT}/ds_records_again.jsonl && $<TARGET_FILE:cganrrt> datagen --benchmark --maps 2 --threads 1 --records ${OUT}/ds_records_bench.jsonl > /dev/null && ${CGANRRT_PYTHON_EXECUTABLE} -c \"import json, sys; rs = [json.loads(l) for l in open(sys.argv[1])]; files = sorted(json.loads(l)['file'] for l in open(sys.argv[2])); assert sorted(r['map'] for r in rs) == files, files; assert all(r['schema'] == 'cganrrt.sample/1' and r['rrt_runs'] == 50 and set(r['stage_s']) == {'map', 'problem', 'truth', 'render', 'encode'} and r['stage_s']['truth'] > 0 for r in rs); assert len([l for l in open(sys.argv[3])]) == 5; print('records-ok')\" ${OUT}/ds_records.jsonl ${OUT}/ds_records/manifest.jsonl ${OUT}/ds_records_bench.jsonl && ${CGANRRT_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/report.py ${OUT}/ds_records.jsonl --out ${OUT}/ds_records_report --by split && grep -q '| 50 RRT runs each | 3 |' ${OUT}/ds_records_report/report.md && echo report-ok")
  set_tests_properties(cli.datagen_records PROPERTIES LABELS integration
    PASS_REGULAR_EXPRESSION "records-ok.*report-ok")
endif()
cganrrt_cli_test(datagen_bad_shard 1 "--shard: expected I/K"
  ABSENT ${OUT}/ds_bad datagen --maps 3 --out ${OUT}/ds_bad --shard 3/2)
cganrrt_cli_test(datagen_config_typo 1 "families.maze.wal: unknown key .did you mean 'wall'"
  ABSENT ${OUT}/ds_typo datagen --maps 3 --out ${OUT}/ds_typo --config ${DATA}/datagen_typo.yaml)
cganrrt_cli_test(datagen_impossible 1 "problem.min_distance: no two points"
  ABSENT ${OUT}/ds_imp datagen --maps 3 --out ${OUT}/ds_imp --config ${DATA}/datagen_impossible.yaml)
cganrrt_cli_test(datagen_unwritable 1 "cannot create the output directory"
  datagen --maps 3 --out /proc/cganrrt/ds)
cganrrt_cli_test(datagen_merge_not_a_dataset 1 "no datagen.yaml"
  datagen --merge --out ${OUT}/not_a_dataset)

# Guided planning whose guidance really happens (check_guided_json.py: a non-empty region, guided
# samples from the first iteration): the classical corridor, a region brought as a PNG, and that
# region bridged when it does not join start and goal.
function(cganrrt_guided_test name json)
  string(JOIN " " args ${ARGN})
  string(JOIN " " checks ${GUIDED_CHECKS})
  add_test(NAME cli.${name} COMMAND sh -c "$<TARGET_FILE:cganrrt> ${args} --json ${OUT}/${json} && python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_guided_json.py ${OUT}/${json} ${checks}")
  set_tests_properties(cli.${name} PROPERTIES LABELS integration PASS_REGULAR_EXPRESSION "guided-ok")
endfunction()
set(GUIDED_CHECKS guidance=corridor)
cganrrt_guided_test(plan_corridor corridor.json plan ${WALL} --planner corridor-informed-rrtstar --iterations 3000)
set(GUIDED_CHECKS bridged=1)
cganrrt_guided_test(plan_guidance_file_bridged byo.json
  plan ${WALL} --planner rrt --guidance ${DATA}/guidance_start_only.png --region-connect on --iterations 5000)
set(GUIDED_CHECKS bridged=0)
cganrrt_guided_test(plan_guidance_file byo_plain.json
  plan ${WALL} --guidance ${DATA}/guidance_start_only.png --region-connect off --iterations 3000)
cganrrt_cli_test(guidance_wrong_size 1 "guidance_32px.png: the guidance is 32x32 pixels, the map 64x64"
  ABSENT ${OUT}/byo_bad.json plan ${WALL} --guidance ${BAD}/guidance_32px.png --json ${OUT}/byo_bad.json)
cganrrt_cli_test(guidance_16bit 1 "guidance_16bit.png: a 16-bit image. expected 8-bit grayscale"
  plan ${WALL} --guidance ${BAD}/guidance_16bit.png)
cganrrt_cli_test(guidance_colour 1 "guidance_colour.png: a colour image .3 channels.. expected 8-bit"
  plan ${WALL} --guidance ${BAD}/guidance_colour.png)
cganrrt_cli_test(guidance_with_cgan 1 "two guidance sources cannot be mixed"
  plan ${WALL} --planner cgan-rrtstar --guidance ${DATA}/guidance_start_only.png)
cganrrt_cli_test(region_connect_typo 1 "--region-connect: .*maybe"
  plan ${WALL} --region-connect maybe)

# SIGKILL at random moments, restart, and compare with an uninterrupted run.
add_test(NAME cli.datagen_kill_resume
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume.sh datagen $<TARGET_FILE:cganrrt> ${OUT}/kill_datagen ${DATA} 6)
set_tests_properties(cli.datagen_kill_resume PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "kill-resume-ok")

# The bad-input suite: broken, huge and wrong-format maps, bad points and numbers, bad configs,
# unwritable outputs. Each must fail with one clear line and no output left behind.
cganrrt_cli_test(map_empty 1 "the file is empty, expected an image"
  plan --map ${BAD}/empty.png --start 1,1 --goal 5,5)
cganrrt_cli_test(map_truncated 1 "truncated.png: not a readable image"
  plan --map ${BAD}/truncated.png --start 1,1 --goal 5,5)
cganrrt_cli_test(map_huge_header 1 "image of 50000x50000 pixels is larger than the limit"
  plan --map ${BAD}/huge_header.png --start 1,1 --goal 5,5)
cganrrt_cli_test(map_text_as_movingai 1 "not_a_map.map: line 1: unexpected header line"
  plan --map ${BAD}/not_a_map.map --start 1,1 --goal 5,5)
cganrrt_cli_test(map_png_as_movingai 1 "png.map: line 1: unexpected header line"
  plan --map ${OUT}/png.map --start 1,1 --goal 5,5)
cganrrt_cli_test(map_png_as_ros 1 "png.yaml: .*(not valid YAML|expected a ROS map_server YAML)"
  plan --map ${OUT}/png.yaml --start 1,1 --goal 5,5)
cganrrt_cli_test(movingai_short 1 "short_rows.map: line 6: expected 4 map rows, found 2"
  plan --map ${BAD}/short_rows.map --start 1,1 --goal 2,2)
cganrrt_cli_test(ros_no_image 1 "image: missing. a ROS map YAML names its image file"
  plan --map ${BAD}/ros_no_image.yaml --start 1,1 --goal 5,5)
cganrrt_cli_test(ros_missing_pgm 1 "nothere.pgm: no such file"
  plan --map ${BAD}/ros_missing_pgm.yaml --start 1,1 --goal 5,5)
cganrrt_cli_test(ros_bad_negate 1 "negate: expected 0 or 1"
  plan --map ${BAD}/ros_bad_negate.yaml --start 1,1 --goal 5,5)
cganrrt_cli_test(ros_resolution_zero 1 "resolution: expected a finite number > 0 .metres per pixel., got 0"
  plan --map ${BAD}/ros_resolution_zero.yaml --start 1,1 --goal 5,5)
cganrrt_cli_test(ros_origin_short 1 "origin: expected .x, y, yaw., exactly three finite numbers"
  plan --map ${BAD}/ros_origin_short.yaml --start 1,1 --goal 5,5)
cganrrt_cli_test(ros_unknown_key 1 "resolutoin: unknown key .did you mean 'resolution'.."
  plan --map ${BAD}/ros_typo.yaml --start 1,1 --goal 5,5)
cganrrt_cli_test(ros_mode_raw 1 "mode: 'raw' is not supported"
  plan --map ${BAD}/ros_mode_raw.yaml --start 1,1 --goal 5,5)
# World coordinates (--frame world): metres in a ROS map's frame.
cganrrt_cli_test(frame_world_png 1 "--frame world: .*wall.png is not a ROS map_server YAML" ABSENT ${OUT}/frame_png.json
  plan ${WALL} --frame world --json ${OUT}/frame_png.json)
cganrrt_cli_test(frame_world_no_origin 1 "has no origin. world coordinates need both"
  plan --map ${BAD}/ros_no_origin.yaml --frame world --start 0.4,1.6 --goal 2.8,1.6)
cganrrt_cli_test(frame_world_outside 1 "start 9,1 m in the map frame, pixel 180,44 is outside the 64x64 map" ABSENT ${OUT}/frame_out.json
  plan --map ${DATA}/ros/map.yaml --frame world --start 9,1 --goal 2.8,1.6 --json ${OUT}/frame_out.json)
cganrrt_cli_test(frame_typo 1 "--frame: expected one of pixel, world, got .world2."
  plan --map ${DATA}/ros/map.yaml --frame world2 --start 0.4,1.6 --goal 2.8,1.6)
add_test(NAME cli.frame_world_round_trip
  COMMAND sh -c "$<TARGET_FILE:cganrrt> plan --map ${DATA}/ros/map.yaml --frame world --start 0.425,1.575 --goal 2.825,1.575 --stop-within 5 --json ${OUT}/frame_world.json && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_world_json.py ${OUT}/frame_world.json")
set_tests_properties(cli.frame_world_round_trip PROPERTIES LABELS integration PASS_REGULAR_EXPRESSION "world-ok")
cganrrt_cli_test(start_equals_goal 1 "start and goal are the same point"
  plan --map ${DATA}/wall.png --start 8,32 --goal 8,32)
cganrrt_cli_test(goal_inf 1 "--goal: expected X,Y with two finite numbers"
  plan --map ${DATA}/wall.png --start 8,32 --goal inf,3)
cganrrt_cli_test(start_three_numbers 1 "start: expected x,y, .*got '8,32,1' .a yaw needs a car"
  plan --map ${DATA}/wall.png --start 8,32,1 --goal 56,32)
cganrrt_cli_test(start_negative 1 "start -1,32 is outside the 64x64 map"
  plan --map ${DATA}/wall.png --start -1,32 --goal 56,32)
cganrrt_cli_test(iterations_negative 1 "iterations: expected a number >= 1, got -5"
  plan ${WALL} --iterations -5)
cganrrt_cli_test(time_limit_zero 1 "--time-limit: expected a number > 0, got 0"
  plan ${WALL} --time-limit 0)
cganrrt_cli_test(stop_within_text 1 "--stop-within: .*'five'"
  plan ${WALL} --stop-within five)
cganrrt_cli_test(guidance_share_absurd 1 "--guidance-share: expected a number in .0, 1., got 1.5"
  plan ${WALL} --planner cgan-rrtstar --guidance-share 1.5)
cganrrt_cli_test(region_grow_negative 1 "--region-grow: expected a number in .0, 64., got -2"
  plan ${WALL} --planner cgan-rrtstar --region-grow -2)
# docs/cli.md has a table row for every option of every command's --help, and no other.
add_test(NAME cli.every_option_documented
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_cli_doc.py $<TARGET_FILE:cganrrt>
          ${PROJECT_SOURCE_DIR}/docs/cli.md)
set_tests_properties(cli.every_option_documented PROPERTIES LABELS integration
                     PASS_REGULAR_EXPRESSION "cli-doc-ok")
# Every relative link and image of the markdown pages names a file that exists.
add_test(NAME docs.links
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_links.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.links PROPERTIES PASS_REGULAR_EXPRESSION "doc-links-ok")
# The README stays a page: at most 120 lines.
add_test(NAME docs.readme_length
  COMMAND sh -c "n=$(wc -l < ${PROJECT_SOURCE_DIR}/README.md); echo \"README: $n lines\"; test $n -le 120 && echo readme-ok")
set_tests_properties(docs.readme_length PROPERTIES PASS_REGULAR_EXPRESSION "readme-ok")
# eval, bench and calibrate name the guidance options as typed, as plan does.
cganrrt_cli_test(eval_samples_zero 1 "--samples: expected a number in .1, 64., got 0"
  eval --data ${OUT}/no_dataset --samples 0)
cganrrt_cli_test(bench_corridor_slack_negative 1 "--corridor-slack: expected a number in .0, 10., got -1"
  bench --data ${OUT}/no_dataset --corridor-slack -1)
cganrrt_cli_test(calibrate_samples_zero 1 "--samples: expected a number in .1, 64., got 0"
  calibrate --data ${OUT}/no_dataset --split val --model ${PROJECT_SOURCE_DIR}/models/default/gen.pt --out ${OUT}/cal_never.pt --samples 0)
cganrrt_cli_test(mirrored_without_samples 2 "--mirrored-samples requires --samples"
  plan ${WALL} --planner cgan-rrtstar --mirrored-samples)
cganrrt_cli_test(inference_mode_typo 1 "--inference: expected one of before, overlap, got 'later'"
  plan ${WALL} --inference later)
cganrrt_cli_test(goal_bias_one 1 "--goal-bias: expected a number in .0, 0.99., got 1"
  plan ${WALL} --goal-bias 1)
cganrrt_cli_test(missing_required 2 "--map is required"
  plan --start 1,1 --goal 5,5)
cganrrt_cli_test(config_wrong_type 1 "planner.step_size: expected a number, got 'six'"
  plan ${WALL} --config ${BAD}/plan_wrong_type.yaml)
cganrrt_cli_test(config_negative 1 "planner.step_size: expected a number > 0, got -6"
  plan ${WALL} --config ${BAD}/plan_negative.yaml)
cganrrt_cli_test(config_not_yaml 1 "not_yaml.yaml: line 2: not valid YAML"
  plan ${WALL} --config ${BAD}/not_yaml.yaml)
cganrrt_cli_test(config_missing 1 "nothere.yaml: no such file"
  plan ${WALL} --config ${BAD}/nothere.yaml)
cganrrt_cli_test(json_is_directory 1 "cannot write: it is a directory"
  plan ${WALL} --json ${OUT})
cganrrt_cli_test(image_unwritable_keeps_json_away 1 "cannot write: directory '/nonexistent'"
  ABSENT ${OUT}/early.json plan ${WALL} --json ${OUT}/early.json --image /nonexistent/x.png)
cganrrt_cli_test(datagen_bad_split 1 "--splits: expected one of train, val, test_seen, test_unseen, got .tests."
  ABSENT ${OUT}/ds_split datagen --maps 3 --out ${OUT}/ds_split --splits val,tests)
cganrrt_cli_test(datagen_zero_maps 1 "--maps: expected a number > 0, got '0'"
  ABSENT ${OUT}/ds_zero datagen --maps 0 --out ${OUT}/ds_zero)
cganrrt_cli_test(datagen_wrong_key 1 "datagen_wrong_type.yaml: maps: unknown key"
  ABSENT ${OUT}/ds_key datagen --maps 3 --out ${OUT}/ds_key --config ${BAD}/datagen_wrong_type.yaml)
cganrrt_cli_test(datagen_other_config 1 "holds a dataset made with a different configuration"
  datagen --maps 3 --seed 99 --out ${OUT}/ds)
set_tests_properties(cli.datagen_other_config PROPERTIES FIXTURES_REQUIRED small_dataset)
cganrrt_cli_test(makemap_bad_family 1 "--family: expected one of rectangles, walls, maze"
  ABSENT ${OUT}/makemap_bad.png makemap --family nope --out ${OUT}/makemap_bad.png)
cganrrt_cli_test(eval_no_dataset 1 "nothing/manifest.jsonl: cannot open"
  ABSENT ${OUT}/eval_nothing eval --data ${OUT}/nothing --out ${OUT}/eval_nothing)
cganrrt_cli_test(bench_no_dataset 1 "nothing/manifest.jsonl: cannot open"
  ABSENT ${OUT}/bench_nothing bench --data ${OUT}/nothing --out ${OUT}/bench_nothing)
cganrrt_cli_test(unknown_subcommand 2 "subcommand is required|not expected"
  fly)

# Cars: a solved run with its JSON checked, and bad input, one clear line each.
set(CAR --map ${DATA}/wall.png --start 8,32,0 --goal 56,32,0)
foreach(motion dubins reeds-shepp)
  add_test(NAME cli.car_${motion}
    COMMAND sh -c "$<TARGET_FILE:cganrrt> plan --map ${DATA}/wall.png --start 8,32,0 --goal 56,32,0 --vehicle ${motion} --turning-radius 6 --robot-radius 1 --iterations 5000 --json ${OUT}/car_${motion}.json --image ${OUT}/car_${motion}.png && python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_car_json.py ${OUT}/car_${motion}.json ${motion}")
  set_tests_properties(cli.car_${motion} PROPERTIES LABELS integration PASS_REGULAR_EXPRESSION "car-ok")
endforeach()
# A car's reference cost, asked for: the reference search's drivable path, no shorter than the
# point robot's optimum and not much longer than the planned path; the point robot's is its exact
# optimum.
add_test(NAME cli.car_reference
  COMMAND sh -c "$<TARGET_FILE:cganrrt> plan --map ${DATA}/wall.png --start 8,32,0 --goal 56,32,0 --vehicle reeds-shepp --turning-radius 6 --robot-radius 1 --iterations 5000 --reference --json ${OUT}/car_reference.json && $<TARGET_FILE:cganrrt> plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --planner exact --json ${OUT}/point_reference.json && python3 -c \"import json, sys; c = json.load(open(sys.argv[1])); p = json.load(open(sys.argv[2])); r = c['reference_cost']; assert 'reference search' in c['reference_source'], c['reference_source']; assert c['lower_bound_2d'] <= r <= c['length'] * 1.05, (r, c['lower_bound_2d'], c['length']); assert c['reference_s'] > 0; assert p['reference_cost'] == p['optimal_length'] and p['reference_source'] == 'the exact optimum'; print('reference-ok')\" ${OUT}/car_reference.json ${OUT}/point_reference.json")
set_tests_properties(cli.car_reference PROPERTIES LABELS integration PASS_REGULAR_EXPRESSION "reference-ok")
cganrrt_cli_test(car_turning_radius_zero 1 "--turning-radius: expected a number > 0, got 0"
  ABSENT ${OUT}/car_zero.json plan ${CAR} --vehicle dubins --turning-radius 0 --json ${OUT}/car_zero.json)
cganrrt_cli_test(car_turning_radius_nan 1 "--turning-radius: expected a number, got 'nan'"
  plan ${CAR} --vehicle dubins --turning-radius nan)
cganrrt_cli_test(car_turning_radius_huge 1 "--turning-radius: 500 px is too large for the 64x64 map"
  plan ${CAR} --vehicle reeds-shepp --turning-radius 500)
cganrrt_cli_test(car_footprint_at_start 1 "start 27,32,0: the car's footprint .a disc of radius 4 px. touches an obstacle .*clearance there is 3 px"
  plan --map ${DATA}/wall.png --start 27,32,0 --goal 56,32,0 --vehicle reeds-shepp --robot-radius 4)
cganrrt_cli_test(car_yaw_not_finite 1 "--start: expected X,Y with two finite numbers, or X,Y,YAW for a car"
  plan --map ${DATA}/wall.png --start 8,32,inf --goal 56,32,0 --vehicle dubins)
cganrrt_cli_test(car_needs_a_yaw 1 "start: a car needs x,y,yaw"
  plan --map ${DATA}/wall.png --start 8,32 --goal 56,32,0 --vehicle dubins)
cganrrt_cli_test(car_exact 1 "planner exact: the exact optimum is the point robot's"
  plan ${CAR} --vehicle dubins --planner exact)
cganrrt_cli_test(car_corridor_se2_point_robot 1 "the heading-aware corridor needs a car"
  plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --planner corridor-se2-rrtstar)
cganrrt_cli_test(car_corridor_se2 0 "corridor-se2-rrtstar: solved"
  plan ${CAR} --vehicle reeds-shepp --turning-radius 6 --robot-radius 1 --planner corridor-se2-rrtstar --iterations 3000)
# The 2-D corridor guides a car's headings along its way to the goal, or leaves them uniform.
foreach(headings flow uniform)
  cganrrt_cli_test(car_corridor_headings_${headings} 0 "corridor-rrtstar: solved"
    plan ${CAR} --vehicle dubins --turning-radius 6 --robot-radius 1 --planner corridor-rrtstar --region-headings ${headings} --iterations 3000)
endforeach()
cganrrt_cli_test(car_region_headings_typo 1 "--region-headings: .*sideways"
  plan ${CAR} --vehicle dubins --planner corridor-rrtstar --region-headings sideways)
# A dead end narrower than the turning circle: a Reeds-Shepp car backs out, a Dubins car cannot,
# and its timeout says what a point robot could do.
cganrrt_cli_test(car_dead_end_reeds_shepp 0 "solved"
  plan --map ${DATA}/dead_end.map --start 70,24,0 --goal 15,24,180 --vehicle reeds-shepp --turning-radius 10 --robot-radius 2 --iterations 8000)
cganrrt_cli_test(car_dead_end_dubins 3 "no path within the budget, though a point robot can reach the goal .*cannot reverse"
  plan --map ${DATA}/dead_end.map --start 70,24,0 --goal 15,24,180 --vehicle dubins --turning-radius 10 --robot-radius 2 --iterations 3000)
# The search on the same dead end: Reeds-Shepp solves it at once; the Dubins car's search expands
# every pose it can reach and says so, with exit code 3.
cganrrt_cli_test(car_search_dead_end_reeds_shepp 0 "search: [0-9]+ expansions, [0-9]+ analytic tries"
  plan --map ${DATA}/dead_end.map --start 70,24,0 --goal 15,24,180 --vehicle reeds-shepp --turning-radius 10 --robot-radius 2 --planner hybrid-astar)
cganrrt_cli_test(car_search_dead_end_dubins 3 "expanded every pose its motions reach .*cannot reverse"
  plan --map ${DATA}/dead_end.map --start 70,24,0 --goal 15,24,180 --vehicle dubins --turning-radius 10 --robot-radius 2 --planner hybrid-astar)

# Limits: a job that would not fit in memory is refused up front; an exact optimum over its time
# budget is reported as unknown (null) while planning goes on, unless --stop-within needs it.
cganrrt_cli_test(memory_refused 1 "this job needs about .* GiB .*lower --iterations"
  ABSENT ${OUT}/huge_job.json plan ${WALL} --iterations 1000000000 --json ${OUT}/huge_job.json)
add_test(NAME cli.optimum_over_budget
  COMMAND sh -c "$<TARGET_FILE:cganrrt> plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --optimum-time-limit 1e-9 --iterations 3000 --json ${OUT}/nobudget.json && grep -q 'optimal_length.: null' ${OUT}/nobudget.json && echo budget-ok")
set_tests_properties(cli.optimum_over_budget PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "budget-ok")
cganrrt_cli_test(stop_within_over_budget 1 "--stop-within needs the exact optimum"
  plan ${WALL} --optimum-time-limit 1e-9 --stop-within 5)

# Map files of the wrong format under a map extension.
add_test(NAME cli.wrong_format_setup
  COMMAND sh -c "cp ${DATA}/wall.png ${OUT}/png.map && cp ${DATA}/wall.png ${OUT}/png.yaml")
set_tests_properties(cli.wrong_format_setup PROPERTIES LABELS integration FIXTURES_SETUP wrong_format)
set_tests_properties(cli.map_png_as_movingai cli.map_png_as_ros PROPERTIES
  FIXTURES_REQUIRED wrong_format)
set_tests_properties(cli.datagen_small PROPERTIES FIXTURES_SETUP small_dataset)

# The OMPL benchmark's records: every run of every planner, with its cost trace.
if(TARGET cganrrt-bench-ompl)
  add_test(NAME cli.bench_ompl_records
    COMMAND sh -c "$<TARGET_FILE:cganrrt-bench-ompl> --maps narrow --seeds 2 --seconds 0.05 --planners cganrrt,k-nearest --json ${OUT}/bench_ompl.json > /dev/null && python3 -c \"import json, sys; j = json.load(open(sys.argv[1])); runs = j['runs']; planners = {r['planner'] for r in runs}; assert planners == {'cganrrt RRT*', 'cganrrt RRT* (whole-box sampling, as OMPL)', 'OMPL RRT* (k-nearest, default)'}, planners; assert len(runs) == 6, len(runs); assert all(r['optimum'] > 0 and r['seed'] in (1, 2) for r in runs); assert all(len(p) == 3 and p[1] >= r['optimum'] - 1e-6 for r in runs for p in r['trace']); print('ompl-records-ok')\" ${OUT}/bench_ompl.json")
  set_tests_properties(cli.bench_ompl_records PROPERTIES LABELS integration
    PASS_REGULAR_EXPRESSION "ompl-records-ok")
  # The same runs as run records (docs/records.md), 2-D and a car's, and rendered.
  if(CGANRRT_PYTHON_EXECUTABLE)
    add_test(NAME cli.bench_ompl_run_records
      COMMAND sh -c "$<TARGET_FILE:cganrrt-bench-ompl> --maps narrow --seeds 2 --seconds 0.05 --planners cganrrt,k-nearest --records ${OUT}/bench_ompl.jsonl > /dev/null && ${CGANRRT_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_records.py ${OUT}/bench_ompl.jsonl 6 && $<TARGET_FILE:cganrrt-bench-ompl> --vehicle dubins --turning-radii 12 --problems 1 --seeds 1 --seconds 0.1 --reference-seconds 0.1 --planners 'cganrrt RRT*' --records ${OUT}/bench_ompl_car.jsonl > /dev/null && ${CGANRRT_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_records.py ${OUT}/bench_ompl_car.jsonl 5 && ${CGANRRT_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/report.py ${OUT}/bench_ompl.jsonl ${OUT}/bench_ompl_car.jsonl --out ${OUT}/bench_ompl_report && grep -q 'dubins' ${OUT}/bench_ompl_report/report.md && echo report-ok")
    set_tests_properties(cli.bench_ompl_run_records PROPERTIES LABELS integration
      PASS_REGULAR_EXPRESSION "records-ok.*records-ok.*report-ok")
  endif()
  if(CGANRRT_WITH_TORCH)
    # Cars: OMPL's BIT* guided by the 2-D corridor's region and by the bundled car model's, each
    # run's record with its cost trace; the region's time is in every time of a guided trace.
    add_test(NAME cli.bench_ompl_car_regions
      COMMAND sh -c "env -u CGANRRT_CAR_MODEL $<TARGET_FILE:cganrrt-bench-ompl> --vehicle reeds-shepp --turning-radii 12 --problems 1 --seeds 1 --seconds 0.3 --reference-seconds 0.3 --planners region --json ${OUT}/bench_ompl_car.json > /dev/null && python3 -c \"import json, sys; j = json.load(open(sys.argv[1])); runs = j['records']; planners = {r['planner'] for r in runs}; assert planners == {'OMPL BIT* + 2-D corridor region', 'OMPL BIT* + CGAN region'}, planners; assert len(runs) == 10, len(runs); assert any(r['trace'] for r in runs); assert all(t[0] > 0 and t[1] >= r['lower_bound_2d'] - 1e-6 for r in runs for t in r['trace']); print('ompl-car-regions-ok')\" ${OUT}/bench_ompl_car.json")
    set_tests_properties(cli.bench_ompl_car_regions PROPERTIES LABELS integration
      PASS_REGULAR_EXPRESSION "ompl-car-regions-ok")
  endif()
endif()

# A car dataset (headings, each map's car in the manifest) scored for cars by both corridors.
add_test(NAME cli.datagen_car
  COMMAND sh -c "rm -rf ${OUT}/car64 && $<TARGET_FILE:cganrrt> datagen --config ${DATA}/datagen_car_64.yaml --out ${OUT}/car64 && grep -q '\"vehicle\"' ${OUT}/car64/manifest.jsonl && echo car-data-ok")
set_tests_properties(cli.datagen_car PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "car-data-ok" FIXTURES_SETUP car_dataset)
add_test(NAME cli.bench_car
  COMMAND sh -c "rm -rf ${OUT}/bench_car && $<TARGET_FILE:cganrrt> bench --data ${OUT}/car64 --no-cgan --problems 1 --seeds 1 --time-limit 0.2 --out ${OUT}/bench_car && python3 -c \"import json, sys; j = json.load(open(sys.argv[1])); names = set(); [names.update(v) for v in j['families'].values()]; assert names == {'rrtstar', 'corridor-rrtstar', 'corridor-se2-rrtstar', 'hybrid-astar', 'corridor-hybrid-astar', 'lattice'}, names; assert 'best cost' in j['reference'], j['reference']; assert all('time_5pct_s' in r for v in j['families'].values() for r in v.values()); print('bench-car-ok')\" ${OUT}/bench_car/bench.json")
set_tests_properties(cli.bench_car PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "bench-car-ok" FIXTURES_REQUIRED car_dataset)
# One record per run (5 families x 6 rows x 1 seed) in docs/records.md's schema, and the renderer
# draws its tables and plots from them.
if(CGANRRT_PYTHON_EXECUTABLE)
  add_test(NAME cli.bench_records
    COMMAND sh -c "rm -rf ${OUT}/bench_records && $<TARGET_FILE:cganrrt> bench --data ${OUT}/car64 --no-cgan --problems 1 --seeds 1 --time-limit 0.1 --out ${OUT}/bench_records && ${CGANRRT_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_records.py ${OUT}/bench_records/records.jsonl 30 && ${CGANRRT_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/report.py ${OUT}/bench_records/records.jsonl --out ${OUT}/bench_records/report && test -s ${OUT}/bench_records/report/report_cost.png && grep -q '| lattice | 1 |' ${OUT}/bench_records/report/report.md && echo report-ok")
  set_tests_properties(cli.bench_records PROPERTIES LABELS integration
    PASS_REGULAR_EXPRESSION "records-ok.*report-ok" FIXTURES_REQUIRED car_dataset)
endif()
# No markdown in any JSON report or record: bench and eval (2-D and cars), plan --json and, where
# it is built, the OMPL benchmark's reports.
set(NO_MD ${OUT}/no_markdown)
set(NO_MD_FILES ${NO_MD}/plan.json ${NO_MD}/plan_car.json)
set(NO_MD_RUNS "$<TARGET_FILE:cganrrt> plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --json ${NO_MD}/plan.json > /dev/null && $<TARGET_FILE:cganrrt> plan --map ${DATA}/wall.png --start 8,32,0 --goal 56,32,0 --vehicle reeds-shepp --turning-radius 4 --robot-radius 1 --iterations 3000 --json ${NO_MD}/plan_car.json > /dev/null")
foreach(set ds car64)
  string(APPEND NO_MD_RUNS " && $<TARGET_FILE:cganrrt> bench --data ${OUT}/${set} --no-cgan --problems 1 --seeds 1 --time-limit 0.1 --out ${NO_MD}/bench_${set} > /dev/null && $<TARGET_FILE:cganrrt> eval --data ${OUT}/${set} --guidance corridor --grid 0 --out ${NO_MD}/eval_${set} > /dev/null")
  foreach(f bench_${set}/bench.json bench_${set}/records.jsonl eval_${set}/eval.json eval_${set}/maps.jsonl)
    list(APPEND NO_MD_FILES ${NO_MD}/${f})
  endforeach()
endforeach()
if(TARGET cganrrt-bench-ompl)
  string(APPEND NO_MD_RUNS " && $<TARGET_FILE:cganrrt-bench-ompl> --maps narrow --seeds 1 --seconds 0.05 --planners cganrrt,k-nearest --json ${NO_MD}/ompl.json --records ${NO_MD}/ompl.jsonl > /dev/null && $<TARGET_FILE:cganrrt-bench-ompl> --vehicle dubins --turning-radii 12 --problems 1 --seeds 1 --seconds 0.1 --reference-seconds 0.1 --planners 'cganrrt RRT*' --json ${NO_MD}/ompl_car.json --records ${NO_MD}/ompl_car.jsonl > /dev/null")
  list(APPEND NO_MD_FILES ${NO_MD}/ompl.json ${NO_MD}/ompl.jsonl ${NO_MD}/ompl_car.json ${NO_MD}/ompl_car.jsonl)
endif()
string(REPLACE ";" " " NO_MD_FILES "${NO_MD_FILES}")
add_test(NAME cli.json_without_markdown
  COMMAND sh -c "rm -rf ${NO_MD} && mkdir -p ${NO_MD} && ${NO_MD_RUNS} && python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_no_markdown.py ${NO_MD_FILES}")
set_tests_properties(cli.json_without_markdown PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "no-markdown-ok" FIXTURES_REQUIRED "small_dataset;car_dataset")
# --turning-radius gives every problem's car one radius; each run's record names its car, and
# bench.json's tallies have a row per family and planner that --planners keeps (and the lattice).
add_test(NAME cli.bench_car_radius
  COMMAND sh -c "rm -rf ${OUT}/bench_car_radius && $<TARGET_FILE:cganrrt> bench --data ${OUT}/car64 --no-cgan --planners rrtstar --turning-radius 5 --problems 1 --seeds 1 --time-limit 0.2 --out ${OUT}/bench_car_radius && python3 -c \"import json, sys; j = json.load(open(sys.argv[1] + '/bench.json')); assert j['turning_radius'] == 5, j['turning_radius']; assert all(set(rows) == {'rrtstar', 'lattice'} and rows['rrtstar']['runs'] == 1 for rows in j['families'].values()), j['families']; runs = [json.loads(line) for line in open(sys.argv[1] + '/records.jsonl')]; assert len(runs) == 10, len(runs); assert all(r['problem']['vehicle']['turning_radius'] == 5 and r['problem']['vehicle']['motion'] in ('dubins', 'reeds-shepp') for r in runs); print('bench-car-radius-ok')\" ${OUT}/bench_car_radius")
set_tests_properties(cli.bench_car_radius PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "bench-car-radius-ok" FIXTURES_REQUIRED car_dataset)
# --planners names rows: one that does not exist, or does not run on the dataset, is one error line.
add_test(NAME cli.bench_planners_checked
  COMMAND sh -c "$<TARGET_FILE:cganrrt> bench --data ${OUT}/car64 --no-cgan --planners rrtstar,astar --problems 1 --out ${OUT}/bench_planners 2>&1; test $? -eq 1 && echo exit-1; $<TARGET_FILE:cganrrt> bench --data ${OUT}/ds --no-cgan --planners hybrid-astar --problems 1 --out ${OUT}/bench_planners 2>&1; test $? -eq 1 && echo exit-1; test ! -e ${OUT}/bench_planners && echo no-output")
set_tests_properties(cli.bench_planners_checked PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "no row 'astar'; the rows are rrtstar, .*exit-1.*hybrid-astar does not run here.*exit-1.*no-output"
  FIXTURES_REQUIRED "small_dataset;car_dataset")
add_test(NAME cli.bench_radius_needs_a_car
  COMMAND sh -c "$<TARGET_FILE:cganrrt> bench --data ${OUT}/ds --no-cgan --turning-radius 5 --problems 1 --seeds 1 --time-limit 0.1 --out ${OUT}/bench_radius_point 2>&1; test $? -eq 1 && echo exit-1")
set_tests_properties(cli.bench_radius_needs_a_car PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "point-robot dataset.*exit-1" FIXTURES_REQUIRED small_dataset)
if(CGANRRT_WITH_TORCH AND CGANRRT_PYTHON_EXECUTABLE)
  # The timing benchmarks' records (train --benchmark, bench-guidance, bench-inference) follow the
  # schema, hold no markdown and render; --records where it has no meaning is one error line.
  set(TIMING ${OUT}/timing)
  add_test(NAME cli.timing_records
    COMMAND sh -c "rm -rf ${TIMING} && mkdir -p ${TIMING} && $<TARGET_FILE:cganrrt> train --config ${PROJECT_SOURCE_DIR}/configs/tiny.yaml --benchmark 1 --records ${TIMING}/train.jsonl > /dev/null && $<TARGET_FILE:cganrrt-bench-guidance> --sizes 256 --repeats 1 --records ${TIMING}/guidance.jsonl > /dev/null && $<TARGET_FILE:cganrrt-bench-inference> --model ${PROJECT_SOURCE_DIR}/models/default/gen.pt --threads 1 --reps 1 --records ${TIMING}/inference.jsonl > /dev/null && for e in fixed frozen; do $<TARGET_FILE:cganrrt-bench-inference> --model ${PROJECT_SOURCE_DIR}/models/default/gen.pt --first-pass $e --records ${TIMING}/executors.jsonl > /dev/null || exit 1; done && ${CGANRRT_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_records.py ${TIMING}/guidance.jsonl 7 && ${CGANRRT_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_records.py ${TIMING}/inference.jsonl 2 && ${CGANRRT_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_records.py ${TIMING}/executors.jsonl 2 && ${CGANRRT_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_no_markdown.py ${TIMING}/train.jsonl ${TIMING}/guidance.jsonl ${TIMING}/inference.jsonl && ${CGANRRT_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/report.py ${TIMING}/guidance.jsonl --by size --out ${TIMING}/report && grep -q '| maze | 1 |' ${TIMING}/report/report.md && echo timing-ok")
  set_tests_properties(cli.timing_records PROPERTIES LABELS integration
    PASS_REGULAR_EXPRESSION "timing-ok")
endif()
if(CGANRRT_WITH_TORCH)
  # A training run's record goes where it can be written, checked before any training.
  add_test(NAME cli.train_records_unwritable
    COMMAND ${EXPECT} --absent ${OUT}/records_unwritable 1 "cannot write"
      $<TARGET_FILE:cganrrt> train --config ${PROJECT_SOURCE_DIR}/configs/tiny.yaml
      --out ${OUT}/records_unwritable --records ${OUT}/no/such/dir/x.jsonl)
  set_tests_properties(cli.train_records_unwritable PROPERTIES LABELS integration)
  # A tiny car model trained on the car dataset; with --vehicle and a cgan planner and no --model
  # the car model is the one used ($CGANRRT_CAR_MODEL, else the bundled one), never the point
  # robot's; a point-robot request with it is refused.
  add_test(NAME cli.train_car
    COMMAND sh -c "rm -rf ${OUT}/car_run && $<TARGET_FILE:cganrrt> train --config ${DATA}/train_car_64.yaml --data ${OUT}/car64 --out ${OUT}/car_run && test -s ${OUT}/car_run/gen.pt && echo car-train-ok")
  set_tests_properties(cli.train_car PROPERTIES LABELS integration
    PASS_REGULAR_EXPRESSION "car-train-ok" FIXTURES_REQUIRED car_dataset FIXTURES_SETUP car_model)
  add_test(NAME cli.plan_car_cgan
    COMMAND sh -c "CGANRRT_CAR_MODEL=${OUT}/car_run/gen.pt $<TARGET_FILE:cganrrt> plan --map ${DATA}/wall.png --start 8,32,0 --goal 56,32,0 --vehicle reeds-shepp --turning-radius 4 --robot-radius 1 --planner cgan-rrtstar --iterations 3000 --json ${OUT}/car_cgan.json && python3 -c \"import json, sys; j = json.load(open(sys.argv[1])); assert j['model'].endswith('car_run/gen.pt'), j['model']; assert j['vehicle']['motion'] == 'reeds-shepp'; assert j['status'] == 'solved'; print('car-cgan-ok')\" ${OUT}/car_cgan.json")
  set_tests_properties(cli.plan_car_cgan PROPERTIES LABELS integration
    PASS_REGULAR_EXPRESSION "car-cgan-ok" FIXTURES_REQUIRED car_model)
  # Without $CGANRRT_CAR_MODEL the bundled car model (models/car, copied beside the build's
  # libraries) guides the car; on a 64 px map its radii are 4x in model pixels.
  add_test(NAME cli.plan_car_bundled_model
    COMMAND sh -c "env -u CGANRRT_CAR_MODEL $<TARGET_FILE:cganrrt> plan --map ${DATA}/wall.png --start 8,32,0 --goal 56,32,0 --vehicle reeds-shepp --turning-radius 4 --robot-radius 0.5 --planner cgan-rrtstar --iterations 3000 --json ${OUT}/car_bundled.json && python3 -c \"import json, sys; j = json.load(open(sys.argv[1])); assert j['model'].endswith('models/car/gen.pt'), j['model']; assert j['region_px'] > 0, j['region_px']; assert j['status'] == 'solved'; print('car-bundled-ok')\" ${OUT}/car_bundled.json")
  set_tests_properties(cli.plan_car_bundled_model PROPERTIES LABELS integration
    PASS_REGULAR_EXPRESSION "car-bundled-ok")
  cganrrt_cli_test(plan_car_model_point_robot 1 "car_run/gen.pt: a car model .turning radius 3-6 model px. guides only cars"
    plan ${WALL} --planner cgan-rrtstar --model ${OUT}/car_run/gen.pt)
  cganrrt_cli_test(plan_car_model_out_of_range 1 "the model serves dubins and reeds-shepp cars of turning radius 3-6 px .model pixels., not a dubins car of turning radius 10 px"
    plan --map ${DATA}/wall.png --start 8,32,0 --goal 56,32,0 --vehicle dubins --turning-radius 10 --robot-radius 1 --planner cgan-rrtstar --model ${OUT}/car_run/gen.pt)
  set_tests_properties(cli.plan_car_model_point_robot cli.plan_car_model_out_of_range PROPERTIES
    FIXTURES_REQUIRED car_model)
endif()
foreach(guidance corridor corridor-se2 truth free)
  add_test(NAME cli.eval_car_${guidance}
    COMMAND sh -c "rm -rf ${OUT}/eval_car_${guidance} && $<TARGET_FILE:cganrrt> eval --data ${OUT}/car64 --guidance ${guidance} --out ${OUT}/eval_car_${guidance} && python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_car_eval.py ${OUT}/eval_car_${guidance}/eval.json ${guidance}")
  set_tests_properties(cli.eval_car_${guidance} PROPERTIES LABELS integration
    PASS_REGULAR_EXPRESSION "car-eval-ok" FIXTURES_REQUIRED car_dataset)
endforeach()

if(CGANRRT_WITH_TORCH)
  # datagen -> train -> gen.pt, through the binary.
  add_test(NAME cli.train_tiny
    COMMAND sh -c "rm -rf ${OUT}/ds64 ${OUT}/run64 && $<TARGET_FILE:cganrrt> datagen --config ${DATA}/datagen_64.yaml --out ${OUT}/ds64 && $<TARGET_FILE:cganrrt> train --config ${PROJECT_SOURCE_DIR}/configs/tiny.yaml --data ${OUT}/ds64 --out ${OUT}/run64 --records ${OUT}/run64.jsonl && test -s ${OUT}/run64/gen.pt && test $(wc -l < ${OUT}/run64/losses.csv) -eq 3 && test -s ${OUT}/run64.jsonl && echo train-ok")
  set_tests_properties(cli.train_tiny PROPERTIES LABELS integration PASS_REGULAR_EXPRESSION "train-ok"
                       FIXTURES_SETUP tiny_model)
  if(CGANRRT_PYTHON_EXECUTABLE)
    # The run's timing record (train --records) against docs/records.md's schema.
    add_test(NAME cli.train_record
      COMMAND ${CGANRRT_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_records.py
              ${OUT}/run64.jsonl 1)
    set_tests_properties(cli.train_record PROPERTIES LABELS integration FIXTURES_REQUIRED tiny_model)
  endif()
  # Guided planning with the tiny model on a 64 px map (its prediction may be empty: then the
  # planner falls back to uniform sampling and says so).
  add_test(NAME cli.plan_cgan
    COMMAND sh -c "$<TARGET_FILE:cganrrt> plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --planner cgan-rrtstar --model ${OUT}/run64/gen.pt --iterations 3000 --json ${OUT}/cgan.json --heatmap ${OUT}/cgan_heat.png --image ${OUT}/cgan.png && grep -q inference_s ${OUT}/cgan.json && grep -q '\"region_grow\": 2' ${OUT}/cgan.json && test -s ${OUT}/cgan_heat.png && echo cgan-ok")
  set_tests_properties(cli.plan_cgan PROPERTIES LABELS integration PASS_REGULAR_EXPRESSION "cgan-ok"
                       FIXTURES_REQUIRED tiny_model)
  # Calibrating the bundled (probability-head) model's threshold on the tiny dataset's validation
  # maps: the choice follows the sweep, the written gen.pt carries it, and eval of that gen.pt
  # reproduces the chosen row.
  set(BUNDLED ${PROJECT_SOURCE_DIR}/models/default/gen.pt)
  add_test(NAME cli.calibrate
    COMMAND sh -c "rm -rf ${OUT}/cal && mkdir -p ${OUT}/cal && $<TARGET_FILE:cganrrt> calibrate --model ${BUNDLED} --data ${OUT}/ds64 --thresholds 0.3,0.5,0.7,0.9 --max-area-ratio 3 --out ${OUT}/cal/gen.pt --report ${OUT}/cal && $<TARGET_FILE:cganrrt> eval --data ${OUT}/ds64 --splits val --model ${OUT}/cal/gen.pt --grid 0 --out ${OUT}/cal/eval && python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_calibrate.py ${OUT}/cal/calibrate.json ${OUT}/cal/gen.pt ${OUT}/cal/eval/eval.json")
  set_tests_properties(cli.calibrate PROPERTIES LABELS integration
                       PASS_REGULAR_EXPRESSION "calibrate-ok" FIXTURES_REQUIRED tiny_model)
  # A cap no threshold meets writes no model; the rgb head has no threshold to calibrate or set.
  cganrrt_cli_test(calibrate_cap_unmet 1 "no threshold keeps the region within 0.01"
    ABSENT ${OUT}/cal_unmet.pt
    calibrate --model ${BUNDLED} --data ${OUT}/ds64 --thresholds 0.5,0.9 --max-area-ratio 0.01 --out ${OUT}/cal_unmet.pt --report ${OUT}/cal_unmet)
  cganrrt_cli_test(calibrate_rgb_head 1 "run64/gen.pt: a region threshold needs a model with the probability head"
    ABSENT ${OUT}/cal_rgb.pt
    calibrate --model ${OUT}/run64/gen.pt --data ${OUT}/ds64 --out ${OUT}/cal_rgb.pt --report ${OUT}/cal_rgb)
  cganrrt_cli_test(plan_threshold_rgb_head 1 "a region threshold needs a model with the probability head"
    plan ${WALL} --planner cgan-rrtstar --model ${OUT}/run64/gen.pt --region-threshold 0.5)
  set_tests_properties(cli.calibrate_cap_unmet cli.calibrate_rgb_head cli.plan_threshold_rgb_head
                       PROPERTIES FIXTURES_REQUIRED tiny_model)
  cganrrt_cli_test(plan_threshold_range 1 "--region-threshold: expected a number in .0.01, 0.99., got 1.5"
    plan ${WALL} --planner cgan-rrtstar --region-threshold 1.5)
  # The prediction overlapped with planning (the bundled model, so the region is not empty): the
  # planner switches to guided samples once it is ready.
  set(GUIDED_CHECKS scale=1)
  cganrrt_guided_test(plan_cgan_overlap overlap.json
    plan --map ${PROJECT_SOURCE_DIR}/maps/example.png --start 12,12 --goal 244,244 --planner cgan-rrtstar --iterations 100000 --inference overlap)
  # Table I end to end on the 64 px dataset: RRT*, CGAN-RRT* and its overlapped variant.
  add_test(NAME cli.bench_tiny
    COMMAND sh -c "rm -rf ${OUT}/bench64 && $<TARGET_FILE:cganrrt> bench --data ${OUT}/ds64 --model ${OUT}/run64/gen.pt --problems 2 --seeds 1 --time-limit 0.2 --out ${OUT}/bench64 && python3 -c \"import json, sys; j = json.load(open(sys.argv[1])); names = set(); [names.update(v) for v in j['families'].values()]; assert names == {'rrtstar', 'cgan-rrtstar', 'cgan-rrtstar-overlap', 'corridor-rrtstar'}, names; print('bench-ok')\" ${OUT}/bench64/bench.json")
  set_tests_properties(cli.bench_tiny PROPERTIES LABELS integration
                       PASS_REGULAR_EXPRESSION "bench-ok" FIXTURES_REQUIRED tiny_model)
  cganrrt_cli_test(plan_cgan_samples 0 "solved"
    plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --planner cgan-rrtstar --model ${OUT}/run64/gen.pt --iterations 2000 --samples 3)
  set_tests_properties(cli.plan_cgan_samples PROPERTIES FIXTURES_REQUIRED tiny_model)
  # Eight samples through the eight symmetries of the square, merged; the JSON says so.
  add_test(NAME cli.plan_cgan_mirrored
    COMMAND sh -c "$<TARGET_FILE:cganrrt> plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --planner cgan-rrtstar --model ${OUT}/run64/gen.pt --iterations 2000 --samples 8 --mirrored-samples --json ${OUT}/mirrored.json && grep -q '\"mirrored_samples\": true' ${OUT}/mirrored.json && echo mirrored-ok")
  set_tests_properties(cli.plan_cgan_mirrored PROPERTIES LABELS integration
                       PASS_REGULAR_EXPRESSION "mirrored-ok" FIXTURES_REQUIRED tiny_model)
  # The bundled model on the example map (its own size) and on the 64 px wall map (scaled up to the
  # model's 256 px), and the tiny 64 px model on the 256 px example map (reduced to 64 px): every
  # run must be guided by a non-empty region in the map's own pixels.
  set(GUIDED_CHECKS scale=1 size=256)
  cganrrt_guided_test(plan_cgan_bundled bundled.json
    plan --map ${PROJECT_SOURCE_DIR}/maps/example.png --start 12,12 --goal 244,244 --planner cgan-rrtstar --iterations 5000)
  set(GUIDED_CHECKS scale=0.25 size=256)
  cganrrt_guided_test(plan_cgan_scaled_up scaled_up.json
    plan ${WALL} --planner cgan-rrtstar --iterations 3000)
  set(GUIDED_CHECKS scale=4 size=64)
  cganrrt_guided_test(plan_cgan_reduced reduced.json
    plan --map ${PROJECT_SOURCE_DIR}/maps/example.png --start 12,12 --goal 244,244 --planner cgan-rrtstar --model ${OUT}/run64/gen.pt --region-connect on --iterations 5000)
  set_tests_properties(cli.plan_cgan_reduced PROPERTIES FIXTURES_REQUIRED tiny_model)
  cganrrt_cli_test(plan_cgan_foreign_model 1 "not a readable TorchScript model"
    plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --planner cgan-rrtstar --model ${DATA}/wall.png)
  add_test(NAME cli.train_kill_resume
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume.sh train $<TARGET_FILE:cganrrt> ${OUT}/kill_train ${DATA} 6)
  set_tests_properties(cli.train_kill_resume PROPERTIES LABELS integration
    PASS_REGULAR_EXPRESSION "kill-resume-ok")
  # A malformed rendezvous: one error line, exit 1, nothing written.
  foreach(case "rank_missing|WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=29790|RANK is not set"
                "rank_range|WORLD_SIZE=2 RANK=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=29790|RANK: expected an integer in .0, 1., got '2'"
                "port_bad|WORLD_SIZE=2 RANK=0 MASTER_ADDR=127.0.0.1 MASTER_PORT=http|MASTER_PORT: expected an integer"
                "addr_missing|WORLD_SIZE=2 RANK=1 MASTER_PORT=29790|MASTER_ADDR is not set")
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 env)
    list(GET parts 2 regex)
    separate_arguments(env_list UNIX_COMMAND "${env}")
    add_test(NAME cli.distributed_env_${name}
      COMMAND ${CMAKE_COMMAND} -E env ${env_list} ${EXPECT} --absent ${OUT}/dist_env_${name} 1
              ${regex} $<TARGET_FILE:cganrrt> train --config ${PROJECT_SOURCE_DIR}/configs/tiny.yaml
              --data ${OUT}/ds64 --out ${OUT}/dist_env_${name})
    set_tests_properties(cli.distributed_env_${name} PROPERTIES LABELS integration)
  endforeach()
  # Data-parallel training, 2 ranks on 127.0.0.1 (tests/apps/distributed_test.sh).
  set(port 29701)
  foreach(mode replicas equivalence kill)
    add_test(NAME cli.distributed_${mode}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/distributed_test.sh ${mode} $<TARGET_FILE:cganrrt>
              ${OUT}/distributed_${mode} ${DATA} ${port})
    set_tests_properties(cli.distributed_${mode} PROPERTIES LABELS integration TIMEOUT 400
      PASS_REGULAR_EXPRESSION "distributed-ok")
    math(EXPR port "${port} + 1")
  endforeach()
  # Broken copies of the 64 px dataset (one image missing, one of the wrong size, one truncated, a
  # torn manifest) and a truncated model: eval must refuse each before writing anything.
  add_test(NAME cli.bad_datasets_setup
    COMMAND sh -c "for d in missing missized truncated torn; do rm -rf ${OUT}/ds64_$d && cp -r ${OUT}/ds64 ${OUT}/ds64_$d; done && rm ${OUT}/ds64_missing/test_seen/000016.png && head -c 400 ${OUT}/ds64/test_seen/000016.png > ${OUT}/ds64_truncated/test_seen/000016.png && cp ${DATA}/wall.png ${OUT}/ds64_missized/test_seen/000016.png && head -c 100 ${OUT}/ds64/manifest.jsonl > ${OUT}/ds64_torn/manifest.jsonl && head -c 3000 ${OUT}/run64/gen.pt > ${OUT}/truncated.pt")
  set_tests_properties(cli.bad_datasets_setup PROPERTIES LABELS integration
    FIXTURES_SETUP bad_datasets FIXTURES_REQUIRED tiny_model)
  set(regex_missing "000016.png: no such file .listed in the dataset manifest")
  set(regex_missized "000016.png: expected input and target side by side")
  set(regex_truncated "000016.png: 400 bytes, but the manifest recorded")
  set(regex_torn "manifest.jsonl: line 1: not a JSON object")
  foreach(kind missing missized truncated torn)
    cganrrt_cli_test(eval_dataset_${kind} 1 "${regex_${kind}}" ABSENT ${OUT}/eval_${kind}
      eval --data ${OUT}/ds64_${kind} --model ${OUT}/run64/gen.pt --out ${OUT}/eval_${kind})
    set_tests_properties(cli.eval_dataset_${kind} PROPERTIES FIXTURES_REQUIRED bad_datasets)
  endforeach()
  cganrrt_cli_test(plan_truncated_model 1 "truncated.pt: not a readable TorchScript model"
    ABSENT ${OUT}/trunc.json
    plan ${WALL} --planner cgan-rrtstar --model ${OUT}/truncated.pt --json ${OUT}/trunc.json)
  set_tests_properties(cli.plan_truncated_model PROPERTIES FIXTURES_REQUIRED bad_datasets)
  cganrrt_cli_test(train_missing_data 1 "no training images"
    train --config ${PROJECT_SOURCE_DIR}/configs/tiny.yaml --data ${OUT}/nothing --out ${OUT}/run_nodata)
  cganrrt_cli_test(train_config_typo 1 "model.ngff: unknown key .did you mean 'ngf'"
    train --config ${DATA}/train_typo.yaml --out ${OUT}/run_typo)
  cganrrt_cli_test(train_bad_size 1 "model.image_size: must be divisible by 2.levels"
    train --config ${DATA}/train_bad_size.yaml --out ${OUT}/run_size)
  cganrrt_cli_test(train_init_from_gen_pt 1 "not a cganrrt training checkpoint"
    train --config ${PROJECT_SOURCE_DIR}/configs/tiny.yaml --data ${OUT}/nothing --out ${OUT}/run_init
    --init ${PROJECT_SOURCE_DIR}/models/default/gen.pt)
  cganrrt_cli_test(train_resume_nothing 1 "nothing to resume"
    train --config ${PROJECT_SOURCE_DIR}/configs/tiny.yaml --data ${DATA} --out ${OUT}/run_none --resume)

  # A native pass above kMaxNativeViewPx is refused with one line, before any output is written.
  add_test(NAME cli.model_view_native_too_large
    COMMAND sh -c "$<TARGET_FILE:cganrrt> makemap --family rooms --size 2304 --out ${OUT}/rooms2304.png >/dev/null && ${EXPECT} --absent ${OUT}/native_large.json 1 'model-view native: .* allowed up to 2048 px' $<TARGET_FILE:cganrrt> plan --map ${OUT}/rooms2304.png --start 10,10 --goal 2290,2290 --planner cgan-rrtstar --model-view native --json ${OUT}/native_large.json")
  set_tests_properties(cli.model_view_native_too_large PROPERTIES LABELS integration)
endif()

# The exact optimum on a MovingAI map with its scenarios: every answer passes the benchmark's
# checks (exact segment test, between the straight line and the 8-connected optimum) and the
# visibility graph's search gives the same lengths; a map without its scenario file is one line.
add_test(NAME cli.bench_exact
  COMMAND $<TARGET_FILE:cganrrt-bench-exact> --scenarios 12 --baseline 3 ${DATA}/movingai/den312d.map)
set_tests_properties(cli.bench_exact PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "Over all 12 problems: .*; 0 answer\\(s\\) failed the checks")
# The same answers as run records: 12 of the mesh, 3 of the visibility graph.
if(CGANRRT_PYTHON_EXECUTABLE)
  add_test(NAME cli.bench_exact_records
    COMMAND sh -c "$<TARGET_FILE:cganrrt-bench-exact> --scenarios 12 --baseline 3 --records ${OUT}/bench_exact.jsonl ${DATA}/movingai/den312d.map > /dev/null && ${CGANRRT_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_records.py ${OUT}/bench_exact.jsonl 15 && ${CGANRRT_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_no_markdown.py ${OUT}/bench_exact.jsonl")
  set_tests_properties(cli.bench_exact_records PROPERTIES LABELS integration
    PASS_REGULAR_EXPRESSION "records-ok.*no-markdown-ok")
endif()
add_test(NAME cli.bench_exact_without_scenarios
  COMMAND sh -c "$<TARGET_FILE:cganrrt-bench-exact> ${DATA}/small.map 2>&1; test $? -eq 1 && echo exit-1")
set_tests_properties(cli.bench_exact_without_scenarios PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "small.map.scen: cannot open the scenario file.*exit-1")

# LibTorch and OpenCV's codecs are plugins opened on first use: neither is linked into the
# binary, a plan without a model (on a PNG or a ROS map) opens neither, and a cgan plan opens
# LibTorch (LD_DEBUG=files lists every object the loader opens).
add_test(NAME cli.links_no_libtorch
  COMMAND sh -c "libs=$(ldd $<TARGET_FILE:cganrrt>) && echo \"$libs\" | grep -q libcganrrt_core && ! echo \"$libs\" | grep -E 'libtorch|libc10|imgcodecs' && echo none-linked")
set_tests_properties(cli.links_no_libtorch PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "^none-linked\n$")
add_test(NAME cli.plan_opens_no_plugin
  COMMAND sh -c "for map in ${DATA}/wall.png ${DATA}/ros/map.yaml; do opened=$(LD_DEBUG=files $<TARGET_FILE:cganrrt> plan --map $map --start 8,32 --goal 56,32 --planner exact 2>&1 >/dev/null) || exit 1; echo \"$opened\" | grep -q 'file=[^ ]*libcganrrt_core' || exit 1; echo \"$opened\" | grep -E 'file=[^ ]*(libtorch|imgcodecs|cganrrt_gan_backend|cganrrt_opencv_codecs)' && exit 1; done; echo opened-none")
set_tests_properties(cli.plan_opens_no_plugin PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "^opened-none\n$")
if(CGANRRT_WITH_TORCH)
  add_test(NAME cli.cgan_plan_opens_libtorch
    COMMAND sh -c "LD_DEBUG=files $<TARGET_FILE:cganrrt> plan --map ${DATA}/wall.png --start 8,32 --goal 56,32 --planner cgan-rrtstar --iterations 2000 2>&1 >/dev/null | grep -c 'file=[^ ]*cganrrt_gan_backend.so.*dynamically loaded'")
  set_tests_properties(cli.cgan_plan_opens_libtorch PROPERTIES LABELS integration
    PASS_REGULAR_EXPRESSION "^[1-9]")
endif()

# A long plan prints its progress once a second; Ctrl-C (SIGINT) ends it with status interrupted,
# exit code 130 and its best path so far in the JSON. --quiet turns the progress lines off.
add_test(NAME cli.plan_interrupted
  COMMAND sh -c "timeout --preserve-status -s INT 2.5 $<TARGET_FILE:cganrrt> plan --map ${PROJECT_SOURCE_DIR}/maps/example.png --start 12,12 --goal 244,244 --iterations 10000000 --json ${OUT}/interrupted.json 2>&1; echo exit-$?; python3 -c \"import json, sys; d = json.load(open(sys.argv[1])); assert d['status'] == 'interrupted', d['status']; assert len(d['path']) > 1 and d['length'] > 0; print('json-interrupted')\" ${OUT}/interrupted.json")
set_tests_properties(cli.plan_interrupted PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "iterations, [0-9]+ nodes, best length [0-9.]+, [0-9.]+ s.*interrupted after.*exit-130.*json-interrupted")
add_test(NAME cli.plan_quiet
  COMMAND sh -c "timeout --preserve-status -s TERM 1.5 $<TARGET_FILE:cganrrt> plan --map ${PROJECT_SOURCE_DIR}/maps/example.png --start 12,12 --goal 244,244 --iterations 10000000 --quiet 2>&1; echo exit-$?")
set_tests_properties(cli.plan_quiet PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "interrupted after.*exit-130" FAIL_REGULAR_EXPRESSION "best length [0-9.]+, ")

# Outputs: a symbolic link stays one (its target is written); a pipe or /dev/stdout is written
# into; `--json -` is standard output; an output that names an input or another output, or an
# empty name, is refused before planning.
set(EXAMPLE_RUN --map ${PROJECT_SOURCE_DIR}/maps/example.png --start 12,12 --goal 244,244 --iterations 3000 --quiet)
string(REPLACE ";" " " EXAMPLE_SH "${EXAMPLE_RUN}")
add_test(NAME cli.json_through_symlink
  COMMAND sh -c "cd ${OUT} && rm -f link.json target.json && ln -s target.json link.json && $<TARGET_FILE:cganrrt> plan ${EXAMPLE_SH} --json link.json 2>/dev/null; test -L link.json && python3 -c \"import json; json.load(open('target.json')); print('link-kept')\"")
set_tests_properties(cli.json_through_symlink PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "link-kept")
add_test(NAME cli.json_to_stdout_and_pipe
  COMMAND sh -c "cd ${OUT} && $<TARGET_FILE:cganrrt> plan ${EXAMPLE_SH} --json - 2>/dev/null | python3 -c \"import json, sys; assert json.load(sys.stdin)['status'] == 'solved'; print('stdout-json')\" && rm -f fifo && mkfifo fifo && (python3 -c \"import json; json.load(open('fifo')); print('fifo-json')\" &) && $<TARGET_FILE:cganrrt> plan ${EXAMPLE_SH} --json fifo 2>/dev/null; sleep 1; test -p fifo && echo fifo-kept")
set_tests_properties(cli.json_to_stdout_and_pipe PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "stdout-json.*fifo-json.*fifo-kept")
cganrrt_cli_test(image_over_map 1 "--image .*example.png: is the --map file"
  plan ${EXAMPLE_RUN} --image ${PROJECT_SOURCE_DIR}/maps/example.png)
cganrrt_cli_test(json_and_image_same 1 "--image .*same.out: is also the --json file"
  ABSENT ${OUT}/same.out
  plan ${EXAMPLE_RUN} --json ${OUT}/same.out --image ${OUT}/same.out)
add_test(NAME cli.json_empty
  COMMAND sh -c "${EXPECT} 1 '--json: expected a file name, got an empty string' $<TARGET_FILE:cganrrt> plan ${EXAMPLE_SH} --json ''")
set_tests_properties(cli.json_empty PROPERTIES LABELS integration)
if(CGANRRT_WITH_TORCH)
  # A failed command removes the output directory it made (the model check fails after it).
  cganrrt_cli_test(eval_failure_leaves_no_directory 1 "no such model file"
    ABSENT ${OUT}/eval_new
    eval --data ${OUT}/ds64 --model ${OUT}/no_such_model.pt --out ${OUT}/eval_new/deeper)
  cganrrt_cli_test(calibrate_refuses_test_split 1 "--split test_seen: a threshold chosen on a test split"
    ABSENT ${OUT}/cal_test
    calibrate --model ${PROJECT_SOURCE_DIR}/models/default/gen.pt --data ${OUT}/ds64 --split test_seen --out ${OUT}/cal_test/gen.pt --report ${OUT}/cal_test)
  set_tests_properties(cli.eval_failure_leaves_no_directory cli.calibrate_refuses_test_split
                       PROPERTIES FIXTURES_REQUIRED tiny_model)
  # 16 bytes overwritten in the middle of the bundled model: the weights' checksum refuses it.
  add_test(NAME cli.damaged_model_refused
    COMMAND sh -c "python3 -c \"import sys; d = bytearray(open(sys.argv[1], 'rb').read()); m = len(d) // 2; d[m:m + 16] = bytes([127]) * 16; open(sys.argv[2], 'wb').write(d)\" ${PROJECT_SOURCE_DIR}/models/default/gen.pt ${OUT}/damaged.pt && ${EXPECT} 1 'damaged.pt: its weights do not match the checksum stored at export' $<TARGET_FILE:cganrrt> plan ${EXAMPLE_SH} --planner cgan-rrtstar --model ${OUT}/damaged.pt")
  set_tests_properties(cli.damaged_model_refused PROPERTIES LABELS integration)
endif()

# Options that do nothing for a request are said once; a bad CGANRRT_MEMORY_LIMIT is bad input.
cganrrt_cli_test(car_options_without_a_car 0 "--robot-radius, --goal-yaw-tolerance: for a car only"
  plan ${WALL} --robot-radius 5 --goal-yaw-tolerance 30 --iterations 3000)
cganrrt_cli_test(model_without_a_cgan_planner 0 "--model: only the cgan planners use a model"
  plan ${WALL} --model ${OUT}/none.pt --iterations 3000)
add_test(NAME cli.memory_limit_not_a_number
  COMMAND sh -c "CGANRRT_MEMORY_LIMIT=abc ${EXPECT} 1 \"CGANRRT_MEMORY_LIMIT: expected a number of bytes, got 'abc'\" $<TARGET_FILE:cganrrt> plan --map ${DATA}/wall.png --start 8,32 --goal 56,32")
set_tests_properties(cli.memory_limit_not_a_number PROPERTIES LABELS integration)
