# libFuzzer harnesses for every parser of outside input. With CGANRRT_FUZZ (clang) they are fuzzers
# (scripts/fuzz.sh runs them); otherwise each links a replay driver and a test runs it over its
# corpus: the seeds from real files plus every crasher found so far.
set(CGANRRT_FUZZ_HARNESSES image_map ros_map movingai_map config manifest model_metadata)
add_custom_target(fuzzers)
foreach(name IN LISTS CGANRRT_FUZZ_HARNESSES)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE cganrrt::core cganrrt::datagen cganrrt::gan_metrics)
  cganrrt_set_warnings(fuzz_${name})
  add_dependencies(fuzzers fuzz_${name})
  if(CGANRRT_FUZZ)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(fuzz_${name} PRIVATE replay_main.cpp)
  endif()
  add_test(NAME fuzz_replay.${name}
           COMMAND fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz_replay.${name} PROPERTIES LABELS unit)
endforeach()
