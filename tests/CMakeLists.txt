include(GoogleTest)

add_library(cganrrt_test_support INTERFACE)
target_include_directories(cganrrt_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# cganrrt_add_gtest(<name> LABEL <label> SOURCES <files...> LIBS <targets...>)
function(cganrrt_add_gtest name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} cganrrt_test_support GTest::gtest_main)
  cganrrt_set_warnings(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

cganrrt_add_gtest(core_tests LABEL unit
  SOURCES core/collision_test.cpp core/config_test.cpp core/map_io_test.cpp core/rng_test.cpp
          core/render_test.cpp core/image_codecs_test.cpp core/stats_test.cpp
          core/heading_bins_test.cpp
  LIBS cganrrt::core)
# OpenCV's codecs are the decoders' oracle.
target_link_libraries(core_tests PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)

cganrrt_add_gtest(planner_tests LABEL unit
  SOURCES planner/point_index_test.cpp planner/tree_test.cpp planner/sampler_test.cpp planner/termination_test.cpp
          planner/optimum_test.cpp planner/conformance_test.cpp
  LIBS cganrrt::planner)

# Cars: steering curves (against OMPL's when present), the clearance field and footprint check
# (against brute force and dense sampling), the car planners.
cganrrt_add_gtest(car_tests LABEL unit
  SOURCES car/steering_test.cpp car/footprint_test.cpp car/car_tree_test.cpp
          car/lattice_test.cpp car/heading_test.cpp car/hybrid_astar_test.cpp
          car/path_check_test.cpp car/gear_runs_test.cpp
  LIBS cganrrt::planner cganrrt::datagen)
if(TARGET cganrrt_ompl_adaptor)
  target_compile_definitions(car_tests PRIVATE CGANRRT_TEST_WITH_OMPL)
  target_link_libraries(car_tests PRIVATE cganrrt::ompl_adaptor)
endif()

cganrrt_add_gtest(datagen_tests LABEL unit
  SOURCES datagen/families_test.cpp datagen/dataset_test.cpp
  LIBS cganrrt::datagen)

cganrrt_add_gtest(gan_metrics_tests LABEL unit SOURCES gan/metrics_test.cpp LIBS cganrrt::gan_metrics)

cganrrt_add_gtest(guided_tests LABEL unit
  SOURCES guided/model_view_test.cpp guided/region_test.cpp guided/guided_planner_test.cpp
          guided/plan_request_test.cpp
  LIBS cganrrt::guided nlohmann_json::nlohmann_json)

if(TARGET cganrrt_ompl_adaptor)
  cganrrt_add_gtest(ompl_adaptor_tests LABEL unit
    SOURCES ompl_adaptor/ompl_adaptor_test.cpp ompl_adaptor/car_space_test.cpp
    LIBS cganrrt::ompl_adaptor)
endif()

if(CGANRRT_WITH_TORCH)
  cganrrt_add_gtest(gan_tests LABEL unit SOURCES gan/gan_test.cpp LIBS cganrrt::gan)
  target_compile_options(gan_tests PRIVATE -Wno-unused-parameter -Wno-conversion)
  # The paper-faithful model was exported before exports stopped moving BatchNorm's running
  # statistics at inference; the default model after.
  target_compile_definitions(gan_tests PRIVATE
    CGANRRT_TEST_MODEL="${PROJECT_SOURCE_DIR}/models/default/gen.pt"
    CGANRRT_LEGACY_MODEL="${PROJECT_SOURCE_DIR}/models/paper_cpu/gen.pt")
  cganrrt_add_gtest(guided_cgan_tests LABEL unit SOURCES guided/cgan_source_test.cpp
    LIBS cganrrt::guided cganrrt::gan)
  target_compile_definitions(guided_cgan_tests PRIVATE
    CGANRRT_TEST_MODEL="${PROJECT_SOURCE_DIR}/models/default/gen.pt"
    CGANRRT_TEST_CAR_MODEL="${PROJECT_SOURCE_DIR}/models/car/gen.pt")
endif()

add_subdirectory(apps)
add_subdirectory(fuzz)

add_test(NAME format_check
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/format_check.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(format_check PROPERTIES LABELS unit)

# The installed package: install to a temporary prefix, build examples/consumer against it, run it.
if(CGANRRT_WITH_TORCH)
  add_test(NAME install.consumer
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(install.consumer PROPERTIES LABELS integration TIMEOUT 600)
endif()

# The Python module's pytest suite (tests/python), against the module in <build>/python.
if(CGANRRT_PYTHON_MODULE_BUILT)
  set(cganrrt_bench_ompl "")
  if(TARGET cganrrt-bench-ompl)
    set(cganrrt_bench_ompl $<TARGET_FILE:cganrrt-bench-ompl>)
  endif()
  add_test(NAME python.pytest
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python/run_pytest.sh ${CGANRRT_PYTHON_EXECUTABLE}
            ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.pytest PROPERTIES LABELS integration TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;CGANRRT_CLI=$<TARGET_FILE:cganrrt>;CGANRRT_SOURCE_DIR=${PROJECT_SOURCE_DIR};CGANRRT_BENCH_OMPL=${cganrrt_bench_ompl}")
endif()
