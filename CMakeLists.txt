cmake_minimum_required(VERSION 3.25)
project(handjog VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(HANDJOG_WERROR "Treat warnings as errors (on in CI)" OFF)
option(HANDJOG_BUILD_TESTS "Build the GoogleTest suites" ON)
set(HANDJOG_BENCH AUTO CACHE STRING
    "Build handjog-bench: AUTO (when Google Benchmark and Orocos KDL are found), ON, OFF")
set_property(CACHE HANDJOG_BENCH PROPERTY STRINGS AUTO ON OFF)

# every dependency comes from Debian's packages (scripts/install-deps.sh)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(mujoco 2.2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
# EGM's messages (src/egm/egm.proto); Debian's protobuf has no CMake package, CMake's
# FindProtobuf module finds it (libprotobuf-dev, protobuf-compiler)
find_package(Protobuf 3.12 REQUIRED)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_package(glfw3 3.3 REQUIRED)  # the live window (render/window_viewer.h)
# MCAP chunk compression (src/log/): Debian's libzstd-dev and liblz4-dev ship
# pkg-config files (lz4 has no CMake config)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)

# The binaries find models/ scenarios/ traces/ at run time (src/core/data_paths.h):
# installed, in PREFIX/share/handjog beside PREFIX/bin; in the build tree, in the
# checkout this one-line file names. It is never installed, and no source path is
# compiled into the code.
file(CONFIGURE OUTPUT ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/handjog-data-dir.txt
     CONTENT "${CMAKE_SOURCE_DIR}\n")

# GCC 12's middle-end reports false positives from inside Eigen 3.4
# (-Wmaybe-uninitialized) and yaml-cpp 0.7 (-Wdangling-pointer) even though they are
# system headers; those two stay off so -Werror judges our code only.
set(HANDJOG_WARNINGS -Wall -Wextra -Wpedantic -Wno-maybe-uninitialized -Wno-dangling-pointer)
if(HANDJOG_WERROR)
  list(APPEND HANDJOG_WARNINGS -Werror)
endif()

# ---- the modules, and the graph the build enforces -------------------------------
# handjog_module(NAME FILES <glob>... [PUBLIC <target>...] [PRIVATE <target>...])
# One static library per module: target handjog_NAME, alias handjog::NAME, built from
# the .cc files FILES match (globs relative to the checkout: "src/core/*"). Headers are
# included as "core/types.h", "render/image.h": relative to src/, or to the checkout for
# render/. A module sees its own headers and those of the modules it links, nothing
# else. Each module has its own include root, build/include/NAME/, holding one symlink
# per header the module owns; linking a module (PUBLIC or PRIVATE) brings its root, so
# including a header of a module you do not depend on fails to compile ("No such
# file"), which the build_graph.* tests below check. PUBLIC are the modules and
# packages the module's headers include; PRIVATE those only its .cc files use. Every
# file under src/ and render/ belongs to exactly one module (checked after the list).
function(handjog_module name)
  cmake_parse_arguments(M "" "" "FILES;PUBLIC;PRIVATE" ${ARGN})
  set(_root ${CMAKE_BINARY_DIR}/include/${name})
  file(REMOVE_RECURSE ${_root})
  file(MAKE_DIRECTORY ${_root})
  set(_srcs)
  foreach(_g ${M_FILES})
    file(GLOB _files CONFIGURE_DEPENDS RELATIVE ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/${_g})
    foreach(_f ${_files})
      if(NOT _f MATCHES "\\.(h|cc)$")
        continue()
      endif()
      get_property(_owner GLOBAL PROPERTY HANDJOG_OWNER_${_f})
      if(_owner)
        message(FATAL_ERROR "${_f} is matched by both handjog_${_owner} and handjog_${name}")
      endif()
      set_property(GLOBAL PROPERTY HANDJOG_OWNER_${_f} ${name})
      set_property(GLOBAL APPEND PROPERTY HANDJOG_OWNED ${_f})
      if(_f MATCHES "\\.cc$")
        list(APPEND _srcs ${CMAKE_SOURCE_DIR}/${_f})
      else()
        string(REGEX REPLACE "^src/" "" _inc ${_f})
        get_filename_component(_dir ${_root}/${_inc} DIRECTORY)
        file(MAKE_DIRECTORY ${_dir})
        file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${_f} ${_root}/${_inc} SYMBOLIC)
      endif()
    endforeach()
  endforeach()
  if(_srcs)
    add_library(handjog_${name} STATIC ${_srcs})
    target_compile_options(handjog_${name} PRIVATE ${HANDJOG_WARNINGS})
    target_include_directories(handjog_${name} PUBLIC ${_root})
    target_link_libraries(handjog_${name} PUBLIC ${M_PUBLIC} PRIVATE ${M_PRIVATE})
  else()
    # headers only: what its headers include is all there is
    add_library(handjog_${name} INTERFACE)
    target_include_directories(handjog_${name} INTERFACE ${_root})
    target_link_libraries(handjog_${name} INTERFACE ${M_PUBLIC})
  endif()
  add_library(handjog::${name} ALIAS handjog_${name})
endfunction()

# bottom to top; DESIGN.md draws the same graph
handjog_module(core        FILES src/core/*
                           PUBLIC Eigen3::Eigen)
# run logs outside the cycle: the MCAP writer, the reader for tests and tools, and the
# decoder of a log's /tf and /scene for `handjog mcap render`
handjog_module(log         FILES src/log/*
                           PUBLIC handjog::core
                           PRIVATE PkgConfig::ZSTD PkgConfig::LZ4 nlohmann_json::nlohmann_json)
handjog_module(config      FILES src/config/*
                           PUBLIC handjog::core yaml-cpp)
handjog_module(kinematics  FILES src/kinematics/*
                           PUBLIC handjog::core PRIVATE urdfdom::urdfdom_model)
handjog_module(gesture     FILES src/gesture/*
                           PUBLIC handjog::core)
handjog_module(teleop      FILES src/teleop/*
                           PUBLIC handjog::core)
# the real-time safety layer links no YAML; safety_yaml reads its config
handjog_module(safety      FILES src/safety/filter_stages.* src/safety/geometry.*
                                 src/safety/limits.* src/safety/safety_config.h
                                 src/safety/safety_filter.* src/safety/input_watchdog.*
                           PUBLIC handjog::core handjog::kinematics)
handjog_module(safety_yaml FILES src/safety/safety_config_yaml.*
                           PUBLIC handjog::safety PRIVATE handjog::config)
handjog_module(teach       FILES src/teach/*
                           PUBLIC handjog::core handjog::kinematics handjog::safety
                           PRIVATE nlohmann_json::nlohmann_json)
handjog_module(stack       FILES src/stack/*
                           PUBLIC handjog::core handjog::gesture handjog::kinematics
                                  handjog::safety handjog::teach handjog::teleop)
# hand sources and traces; hand_net the Leap WebSocket client and server (Beast)
handjog_module(hand        FILES src/hand/hand_* src/hand/leap_frame_parser.*
                                 src/hand/leap_json.* src/hand/leap_recording.*
                                 src/hand/trace*
                           PUBLIC handjog::core handjog::config
                           PRIVATE nlohmann_json::nlohmann_json)
handjog_module(hand_net    FILES src/hand/leap_websocket_source.* src/hand/leap_service.*
                                 src/hand/latest_mailbox.h
                           PUBLIC handjog::hand Threads::Threads
                           PRIVATE handjog::config Boost::headers nlohmann_json::nlohmann_json)
handjog_module(labcomm     FILES src/labcomm/*
                           PRIVATE handjog::core)
# EGM (ABB Externally Guided Motion): the protobuf messages, generated from
# src/egm/egm.proto into build/proto/egm/egm.pb.*, and the UDP socket
set(_egm_pb_dir ${CMAKE_BINARY_DIR}/proto)
set(_egm_pb ${_egm_pb_dir}/egm/egm.pb.cc ${_egm_pb_dir}/egm/egm.pb.h)
file(MAKE_DIRECTORY ${_egm_pb_dir}/egm)
add_custom_command(OUTPUT ${_egm_pb}
                   COMMAND protobuf::protoc --cpp_out=${_egm_pb_dir} -I ${CMAKE_SOURCE_DIR}/src
                           ${CMAKE_SOURCE_DIR}/src/egm/egm.proto
                   DEPENDS ${CMAKE_SOURCE_DIR}/src/egm/egm.proto
                   COMMENT "protoc src/egm/egm.proto")
handjog_module(egm         FILES src/egm/*
                           PUBLIC handjog::core protobuf::libprotobuf)
target_sources(handjog_egm PRIVATE ${_egm_pb})
# generated code is judged by protoc's authors, not by our warnings
set_source_files_properties(${_egm_pb_dir}/egm/egm.pb.cc PROPERTIES COMPILE_OPTIONS -w)
target_include_directories(handjog_egm SYSTEM PUBLIC ${_egm_pb_dir})
handjog_module(backend     FILES src/backend/* src/backend/sim/* src/backend/labcomm/*
                                 src/backend/egm/*
                           PUBLIC handjog::core handjog::labcomm handjog::egm mujoco::mujoco
                                  Threads::Threads
                           PRIVATE Boost::headers)
handjog_module(render      FILES render/*
                           PUBLIC mujoco::mujoco
                           PRIVATE ${OSMESA_LIBRARY} PNG::PNG glfw)
target_include_directories(handjog_render PRIVATE ${OSMESA_INCLUDE_DIR})
# the scenario layer in five: the loops and the teach hook they run between cycles;
# the spec and the monitors that judge a run; what a run leaves (frames, video, plots,
# series, the live view); the runner with the suite page; the fuzz campaign on top
handjog_module(scenario_loop     FILES src/scenario/closed_loop.* src/scenario/live_loop.*
                                       src/scenario/labcomm_loop.* src/scenario/teach_hook.*
                                       src/scenario/egm_loop.*
                                 PUBLIC handjog::backend handjog::hand handjog::stack
                                 PRIVATE handjog::kinematics)
handjog_module(scenario_monitors FILES src/scenario/scenario_spec.* src/scenario/monitor*
                                       src/scenario/geom_distance.*
                                       src/scenario/cell_ground_truth.*
                                       src/scenario/expectation_kinds.*
                                 PUBLIC handjog::scenario_loop handjog::config
                                 PRIVATE handjog::teleop)
handjog_module(scenario_report   FILES src/scenario/*recorder.* src/scenario/scenario_plots.*
                                       src/scenario/frame_writer.* src/scenario/video_observer.*
                                       src/scenario/hand_view.* src/scenario/live_view.*
                                       src/scenario/mcap_observer.*
                                 PUBLIC handjog::scenario_monitors handjog::render handjog::log)
handjog_module(scenario          FILES src/scenario/runner.* src/scenario/scenario_resources.*
                                       src/scenario/suite_report.* src/scenario/suite_run.*
                                       src/scenario/junit_report.*
                                 PUBLIC handjog::scenario_report
                                 PRIVATE handjog::safety_yaml nlohmann_json::nlohmann_json)
handjog_module(scenario_fuzz     FILES src/scenario/fuzz.*
                                 PUBLIC handjog::scenario
                                 PRIVATE handjog::safety_yaml)

# every file of the modules' folders has exactly one home
file(GLOB_RECURSE _all CONFIGURE_DEPENDS RELATIVE ${CMAKE_SOURCE_DIR}
     ${CMAKE_SOURCE_DIR}/src/*.h ${CMAKE_SOURCE_DIR}/src/*.cc
     ${CMAKE_SOURCE_DIR}/render/*.h ${CMAKE_SOURCE_DIR}/render/*.cc)
get_property(_owned GLOBAL PROPERTY HANDJOG_OWNED)
foreach(_f ${_all})
  if(NOT _f MATCHES "^src/(app|bench)/" AND NOT _f IN_LIST _owned)
    message(FATAL_ERROR "${_f} belongs to no module: add it to a handjog_module() FILES")
  endif()
endforeach()

# the programs see every module; app/ and bench/ headers are their own
file(GLOB _app_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/app/*.cc)
if(_app_srcs)
  add_executable(handjog ${_app_srcs})
  target_compile_options(handjog PRIVATE ${HANDJOG_WARNINGS})
  file(REMOVE_RECURSE ${CMAKE_BINARY_DIR}/include/app)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/include/app)
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/src/app ${CMAKE_BINARY_DIR}/include/app/app SYMBOLIC)
  target_include_directories(handjog PRIVATE ${CMAKE_BINARY_DIR}/include/app)
  target_link_libraries(handjog PRIVATE handjog::scenario_fuzz handjog::hand_net
                        handjog::safety_yaml handjog::log CLI11::CLI11)
endif()

# the benchmark suite (Google Benchmark, and Orocos KDL for the side-by-side), a
# separate binary so the main one never links KDL; `handjog bench` runs it. Optional:
# AUTO builds it when both are found, ON requires them, OFF skips it; without it
# `handjog bench` says it was not built (exit 3).
set(_bench OFF)
if(HANDJOG_BENCH STREQUAL "ON")
  find_package(benchmark REQUIRED)
  find_library(KDL_LIBRARY orocos-kdl REQUIRED)
  find_library(KDL_PARSER_LIBRARY kdl_parser REQUIRED)
  set(_bench ON)
elseif(HANDJOG_BENCH STREQUAL "AUTO")
  find_package(benchmark QUIET)
  find_library(KDL_LIBRARY orocos-kdl)
  find_library(KDL_PARSER_LIBRARY kdl_parser)
  if(benchmark_FOUND AND KDL_LIBRARY AND KDL_PARSER_LIBRARY)
    set(_bench ON)
  else()
    message(STATUS "handjog-bench not built: Google Benchmark or Orocos KDL (kdl_parser) not found")
  endif()
elseif(NOT HANDJOG_BENCH STREQUAL "OFF")
  message(FATAL_ERROR "HANDJOG_BENCH=${HANDJOG_BENCH}: expected AUTO, ON or OFF")
endif()
if(_bench)
  file(GLOB _bench_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/bench/*.cc)
  # with the progress line handjog's commands draw (src/app/progress.*)
  add_executable(handjog-bench ${_bench_srcs} ${CMAKE_SOURCE_DIR}/src/app/progress.cc)
  target_compile_options(handjog-bench PRIVATE ${HANDJOG_WARNINGS})
  target_include_directories(handjog-bench PRIVATE ${CMAKE_BINARY_DIR}/include/app)
  target_link_libraries(handjog-bench PRIVATE handjog::scenario handjog::scenario_fuzz handjog::safety_yaml
                        handjog::log benchmark::benchmark
                        ${KDL_PARSER_LIBRARY} ${KDL_LIBRARY})
  if(TARGET handjog)
    add_dependencies(handjog handjog-bench)
  endif()
endif()

# `make install PREFIX=P` (cmake --install BUILD --prefix P): the binaries in P/bin,
# what scenarios read at run time in P/share/handjog. The layout is fixed (bin/ and
# share/handjog/ side by side): the binary finds its data relative to itself.
if(TARGET handjog)
  install(TARGETS handjog RUNTIME DESTINATION bin)
endif()
if(TARGET handjog-bench)
  install(TARGETS handjog-bench RUNTIME DESTINATION bin)
endif()
install(DIRECTORY models/ DESTINATION share/handjog/models PATTERN "*.png" EXCLUDE)
install(DIRECTORY traces/ DESTINATION share/handjog/traces)
file(GLOB _installed_scenarios CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenarios/*.yaml)
install(FILES ${_installed_scenarios} DESTINATION share/handjog/scenarios)

if(HANDJOG_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # the tests' shared helpers (tests/common: files, child processes, MuJoCo models),
  # header-only, with the tests' own path to the source tree
  add_library(handjog_test_common INTERFACE)
  target_include_directories(handjog_test_common INTERFACE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(handjog_test_common INTERFACE HANDJOG_TEST_ROOT="${CMAKE_SOURCE_DIR}")
  target_link_libraries(handjog_test_common INTERFACE GTest::gtest nlohmann_json::nlohmann_json)
  # one test executable per tests/ folder, linking the module it mirrors
  function(handjog_tests name)
    file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/${name}/*_test.cc)
    if(NOT _srcs)
      return()
    endif()
    add_executable(${name}_tests ${_srcs})
    target_compile_options(${name}_tests PRIVATE ${HANDJOG_WARNINGS})
    # tests read the checkout's files (fixtures too), the binaries never do: kRoot in
    # tests/common/files.h
    target_link_libraries(${name}_tests PRIVATE ${ARGN} handjog_test_common GTest::gtest_main
                          GTest::gmock)
    set(_filter "")
    if(DEFINED HANDJOG_TESTS_FILTER_${name})
      set(_filter TEST_FILTER ${HANDJOG_TESTS_FILTER_${name}})
    endif()
    gtest_discover_tests(${name}_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} ${_filter}
                         DISCOVERY_TIMEOUT 30 PROPERTIES LABELS unit)
  endfunction()
  handjog_tests(core        handjog::core)
  # the ring that hands the MCAP log's snapshots to its thread, under GCC's
  # ThreadSanitizer: the same tests, built with the ring's source, fail on a data race
  add_executable(spsc_ring_tsan_tests ${CMAKE_SOURCE_DIR}/tests/core/spsc_ring_test.cc
                                      ${CMAKE_SOURCE_DIR}/src/core/spsc_ring.cc)
  target_include_directories(spsc_ring_tsan_tests PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_compile_options(spsc_ring_tsan_tests PRIVATE ${HANDJOG_WARNINGS} -fsanitize=thread -O1 -g)
  target_link_options(spsc_ring_tsan_tests PRIVATE -fsanitize=thread)
  target_link_libraries(spsc_ring_tsan_tests PRIVATE GTest::gtest_main)
  add_test(NAME SpscRing.UnderThreadSanitizer COMMAND spsc_ring_tsan_tests)
  set_tests_properties(SpscRing.UnderThreadSanitizer PROPERTIES LABELS unit
                       ENVIRONMENT TSAN_OPTIONS=halt_on_error=1:exitcode=66)
  handjog_tests(config      handjog::config)
  handjog_tests(log         handjog::log)
  handjog_tests(kinematics  handjog::kinematics mujoco::mujoco)
  handjog_tests(hand        handjog::hand_net)
  handjog_tests(gesture     handjog::gesture handjog::hand)
  handjog_tests(teleop      handjog::teleop)
  handjog_tests(safety      handjog::safety_yaml mujoco::mujoco)
  handjog_tests(stack       handjog::stack handjog::hand handjog::backend handjog::safety_yaml)
  handjog_tests(teach       handjog::teach handjog::safety_yaml)
  handjog_tests(labcomm     handjog::labcomm)
  handjog_tests(egm         handjog::egm)
  handjog_tests(backend     handjog::backend)
  handjog_tests(render      handjog::render handjog::core)
  # SuiteTest judges the suite the scenario.* tests below write into scenario-out
  # (its cases share one SetUpTestSuite): one process, after all of them
  set(HANDJOG_TESTS_FILTER_scenario "-SuiteTest.*")
  handjog_tests(scenario    handjog::scenario_fuzz handjog::safety_yaml)
  if(TARGET scenario_tests)
    add_test(NAME SuiteTest.EveryScenarioInOneReport
             COMMAND scenario_tests --gtest_filter=SuiteTest.*
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(SuiteTest.EveryScenarioInOneReport PROPERTIES LABELS unit
                         ENVIRONMENT HANDJOG_SUITE_DIR=${CMAKE_BINARY_DIR}/scenario-out
                         FIXTURES_REQUIRED scenario_runs)
  endif()
  # the install tests share one `cmake --install` (the binaries are large): one
  # process, registered below
  set(HANDJOG_TESTS_FILTER_integration "-Install.*")
  handjog_tests(integration handjog::scenario_fuzz handjog::hand_net handjog::safety_yaml handjog::log)
  if(TARGET integration_tests)
    # the end-to-end tests run the real binary; the install test installs this build
    target_compile_definitions(integration_tests PRIVATE HANDJOG_BINARY="$<TARGET_FILE:handjog>"
                               HANDJOG_BUILD_DIR="${CMAKE_BINARY_DIR}"
                               HANDJOG_CMAKE="${CMAKE_COMMAND}")
    add_dependencies(integration_tests handjog)
    add_test(NAME Install.IntoATemporaryPrefix
             COMMAND integration_tests --gtest_filter=Install.*
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(Install.IntoATemporaryPrefix PROPERTIES LABELS unit TIMEOUT 300)
  endif()

  # the hostile-input suites (tests/hostile/<format>/cases.yaml): every case runs the
  # real binary on a bad input and checks its one-line refusal and exit code
  handjog_tests(hostile yaml-cpp)
  if(TARGET hostile_tests)
    target_compile_definitions(hostile_tests PRIVATE HANDJOG_BINARY="$<TARGET_FILE:handjog>")
    add_dependencies(hostile_tests handjog)
    # a new or edited case is discovered when the suites' manifests change
    file(GLOB _hostile_cases CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/hostile/*/cases.yaml)
    set_property(SOURCE ${CMAKE_SOURCE_DIR}/tests/hostile/hostile_test.cc APPEND PROPERTY
                 OBJECT_DEPENDS ${_hostile_cases})
  endif()

  # the module graph, checked by the compiler (build_graph.* tests)
  include(tests/build_graph/probes.cmake)

  # every scenario file is a test of its own: the runner's exit code is the verdict.
  # One CTest run is one suite run: scenario-out.clean first removes the reports an
  # earlier ctest left in scenario-out, then every scenario process writes its report
  # with the same run id (HANDJOG_RUN_ID), so each one's index.html shows this run's
  # scenarios, all of them once the last has written
  add_test(NAME scenario-out.clean
           COMMAND handjog scenario --clean --out ${CMAKE_BINARY_DIR}/scenario-out
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(scenario-out.clean PROPERTIES LABELS scenario FIXTURES_SETUP scenario_clean)
  file(GLOB _scenarios CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenarios/*.yaml)
  foreach(_s ${_scenarios})
    get_filename_component(_n ${_s} NAME_WE)
    set(_video "")
    if(_n STREQUAL "wall_stop")
      set(_video --video)   # the suite's one video (SuiteTest plays it)
    endif()
    add_test(NAME scenario.${_n}
             COMMAND handjog scenario ${_s} --out ${CMAKE_BINARY_DIR}/scenario-out ${_video}
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(scenario.${_n} PROPERTIES LABELS scenario FIXTURES_SETUP scenario_runs
                         FIXTURES_REQUIRED scenario_clean ENVIRONMENT HANDJOG_RUN_ID=ctest)
  endforeach()
  # the safety layer's randomized property test: 1000 seeded random traces closed loop
  # on every core (so it takes every ctest slot), each failure shrunk to a replay in
  # fuzz-out/runs/. About 1 min idle on 2 cores, 3 min while other builds share them;
  # the timeout leaves room for shrinking a few dozen failures on top
  cmake_host_system_information(RESULT _cores QUERY NUMBER_OF_LOGICAL_CORES)
  add_test(NAME fuzz.safety
           COMMAND handjog fuzz --traces 1000 --seed 2 --jobs 0 --out ${CMAKE_BINARY_DIR}/fuzz-out
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(fuzz.safety PROPERTIES LABELS fuzz PROCESSORS ${_cores} TIMEOUT 900)
  # a campaign across machines: a one-node Slurm cluster on loopback runs 4 shards
  # through scripts/fuzz-slurm.sh, the merge must equal a local run. About 25 s on 2
  # busy cores (two tasks at a time); skipped (77) where Slurm is not installed,
  # failed in CI, whose install-deps.sh --test installs it
  add_test(NAME slurm.fuzz_campaign
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/integration/fuzz_slurm_test.sh $<TARGET_FILE:handjog>
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(slurm.fuzz_campaign PROPERTIES LABELS "fuzz;slurm" PROCESSORS 2 TIMEOUT 300
                       SKIP_RETURN_CODE 77)
endif()
