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
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_package(glfw3 3.3 REQUIRED)  # the live window (render/window_viewer.h)

# the source tree's root, so tools and tests find models/ scenarios/ traces/
set(HANDJOG_SOURCE_DIR ${CMAKE_SOURCE_DIR})

# GCC 12's middle-end reports false positives from inside Eigen 3.4
# (-Wmaybe-uninitialized) and yaml-cpp 0.7 (-Wdangling-pointer) even though they are
# system headers; those two stay off so -Werror judges our code only.
set(HANDJOG_WARNINGS -Wall -Wextra -Wpedantic -Wno-maybe-uninitialized -Wno-dangling-pointer)
if(HANDJOG_WERROR)
  list(APPEND HANDJOG_WARNINGS -Werror)
endif()

# handjog_module(NAME DIRS DEPS...): one static library per source folder, target
# handjog_NAME with alias handjog::NAME, every .cc of DIRS (a ;-list, not recursing),
# the same warnings everywhere. Headers are included as "src-relative/file.h".
function(handjog_module name dirs)
  set(_srcs)
  foreach(_d ${dirs})
    file(GLOB _s CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${_d}/*.cc)
    list(APPEND _srcs ${_s})
  endforeach()
  if(_srcs)
    set(_kind PUBLIC)
    add_library(handjog_${name} STATIC ${_srcs})
    target_compile_options(handjog_${name} PRIVATE ${HANDJOG_WARNINGS})
  else()
    # a folder still being written has no sources yet: headers only
    set(_kind INTERFACE)
    add_library(handjog_${name} INTERFACE)
  endif()
  add_library(handjog::${name} ALIAS handjog_${name})
  target_include_directories(handjog_${name} ${_kind} ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
  target_compile_definitions(handjog_${name} ${_kind}
    HANDJOG_SOURCE_DIR="${HANDJOG_SOURCE_DIR}")
  target_link_libraries(handjog_${name} ${_kind} ${ARGN})
endfunction()

handjog_module(core       src/core       Eigen3::Eigen)
handjog_module(config     src/config     handjog::core yaml-cpp)
handjog_module(kinematics src/kinematics handjog::core urdfdom::urdfdom_model)
handjog_module(hand       src/hand       handjog::core handjog::config nlohmann_json::nlohmann_json Boost::headers Threads::Threads)
handjog_module(gesture    src/gesture    handjog::core)
handjog_module(teleop     src/teleop     handjog::core handjog::kinematics)
handjog_module(safety     src/safety     handjog::core handjog::kinematics handjog::config)
handjog_module(teach      src/teach      handjog::core handjog::kinematics handjog::safety
                                         nlohmann_json::nlohmann_json)
handjog_module(stack      src/stack      handjog::core handjog::kinematics handjog::gesture
                                         handjog::teach
                                         handjog::teleop handjog::safety yaml-cpp)
handjog_module(labcomm    src/labcomm    handjog::core)
handjog_module(backend    "src/backend/sim;src/backend/labcomm"
                                         handjog::core handjog::labcomm mujoco::mujoco
                                         Boost::headers Threads::Threads)
handjog_module(render     render         handjog::core mujoco::mujoco ${OSMESA_LIBRARY} PNG::PNG glfw)
get_target_property(_rtype handjog_render TYPE)
if(_rtype STREQUAL "INTERFACE_LIBRARY")
  target_include_directories(handjog_render INTERFACE ${OSMESA_INCLUDE_DIR})
else()
  target_include_directories(handjog_render PUBLIC ${OSMESA_INCLUDE_DIR})
endif()
handjog_module(scenario   src/scenario   handjog::stack handjog::hand handjog::backend
                                         handjog::render handjog::config nlohmann_json::nlohmann_json)

file(GLOB _app_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/app/*.cc)
if(_app_srcs)
  add_executable(handjog ${_app_srcs})
  target_compile_options(handjog PRIVATE ${HANDJOG_WARNINGS})
  target_link_libraries(handjog PRIVATE handjog::scenario CLI11::CLI11)
endif()

# the benchmark suite (Google Benchmark, and Orocos KDL for the side-by-side), a
# separate binary so the main one never links KDL; `handjog bench` runs it
find_package(benchmark REQUIRED)
find_library(KDL_LIBRARY orocos-kdl REQUIRED)
find_library(KDL_PARSER_LIBRARY kdl_parser REQUIRED)
file(GLOB _bench_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/bench/*.cc)
add_executable(handjog-bench ${_bench_srcs})
target_compile_options(handjog-bench PRIVATE ${HANDJOG_WARNINGS})
target_link_libraries(handjog-bench PRIVATE handjog::scenario benchmark::benchmark
                      ${KDL_PARSER_LIBRARY} ${KDL_LIBRARY})
if(TARGET handjog)
  add_dependencies(handjog handjog-bench)
endif()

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
  handjog_tests(config      handjog::config)
  handjog_tests(kinematics  handjog::kinematics mujoco::mujoco)
  handjog_tests(hand        handjog::hand)
  handjog_tests(gesture     handjog::gesture)
  handjog_tests(teleop      handjog::teleop)
  handjog_tests(safety      handjog::safety mujoco::mujoco)
  handjog_tests(stack       handjog::stack handjog::hand)
  handjog_tests(teach       handjog::teach)
  handjog_tests(labcomm     handjog::labcomm)
  handjog_tests(backend     handjog::backend)
  handjog_tests(render      handjog::render)
  # SuiteTest judges the suite the scenario.* tests below write into scenario-out
  # (its cases share one SetUpTestSuite): one process, after all of them
  set(HANDJOG_TESTS_FILTER_scenario "-SuiteTest.*")
  handjog_tests(scenario    handjog::scenario)
  if(TARGET scenario_tests)
    add_test(NAME SuiteTest.EveryScenarioInOneReport
             COMMAND scenario_tests --gtest_filter=SuiteTest.*
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(SuiteTest.EveryScenarioInOneReport PROPERTIES LABELS unit
                         ENVIRONMENT HANDJOG_SUITE_DIR=${CMAKE_BINARY_DIR}/scenario-out
                         FIXTURES_REQUIRED scenario_runs)
  endif()
  handjog_tests(integration handjog::scenario)
  if(TARGET integration_tests)
    # the end-to-end tests run the real binary
    target_compile_definitions(integration_tests PRIVATE HANDJOG_BINARY="$<TARGET_FILE:handjog>")
    add_dependencies(integration_tests handjog)
  endif()

  # every scenario file is a test of its own: the runner's exit code is the verdict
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
    set_tests_properties(scenario.${_n} PROPERTIES LABELS scenario FIXTURES_SETUP scenario_runs)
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
endif()
