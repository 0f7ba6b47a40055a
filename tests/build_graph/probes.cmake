# The module graph, checked by the compiler. Each probe is one generated source file,
# `#include "HEADER"` and nothing else, compiled as an object library (never part of
# `all`) that links MODULE the way a .cc file of MODULE sees the tree. The test
# build_graph.NAME builds it: a probe marked `refused` passes only when the compiler
# stops at that very include with "No such file" (so a typo, or a header that breaks
# for another reason, does not pass); one marked `builds` passes when it compiles.
# Rerun any of them by hand: cmake --build build --target probe_NAME
#
# handjog_probe(NAME MODULE HEADER refused|builds)
function(handjog_probe name module header expect)
  set(_src ${CMAKE_BINARY_DIR}/probes/${name}.cc)
  string(MAKE_C_IDENTIFIER "${name}" _id)
  file(CONFIGURE OUTPUT ${_src} CONTENT
       "// build_graph.${name}: handjog::${module} including ${header} (${expect})\n#include \"${header}\"\nint handjog_probe_${_id} = 0;\n")
  add_library(probe_${name} OBJECT EXCLUDE_FROM_ALL ${_src})
  target_compile_options(probe_${name} PRIVATE ${HANDJOG_WARNINGS})
  target_link_libraries(probe_${name} PRIVATE handjog::${module})
  add_test(NAME build_graph.${name}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target probe_${name})
  # the probes share the build tree: one at a time
  set_tests_properties(build_graph.${name} PROPERTIES LABELS unit
                       RESOURCE_LOCK handjog_build_tree TIMEOUT 300)
  if(expect STREQUAL "refused")
    string(REGEX REPLACE "([.+])" "\\\\\\1" _h "${header}")
    set_tests_properties(build_graph.${name} PROPERTIES
                         PASS_REGULAR_EXPRESSION "${_h}: No such file")
  elseif(NOT expect STREQUAL "builds")
    message(FATAL_ERROR "handjog_probe(${name}): expected refused or builds, not ${expect}")
  endif()
endfunction()

# a module cannot see the modules above it, nor a neighbour it does not link
handjog_probe(core_sees_no_config            core              config/yaml_reader.h        refused)
handjog_probe(kinematics_sees_no_safety      kinematics        safety/safety_filter.h      refused)
handjog_probe(gesture_sees_no_teleop         gesture           teleop/teleop.h             refused)
handjog_probe(teleop_sees_no_kinematics      teleop            kinematics/robot_model.h    refused)
handjog_probe(safety_sees_no_stack           safety            stack/control_stack.h       refused)
handjog_probe(safety_sees_no_teach           safety            teach/action.h              refused)
handjog_probe(teach_sees_no_stack            teach             stack/control_stack.h       refused)
handjog_probe(stack_sees_no_scenario         stack             scenario/closed_loop.h      refused)
handjog_probe(labcomm_sees_no_backend        labcomm           backend/robot_backend.h     refused)
handjog_probe(backend_sees_no_stack          backend           stack/control_stack.h       refused)
handjog_probe(render_sees_no_scenario        render            scenario/closed_loop.h      refused)
# the real-time safety target has no YAML: neither the reader nor its own loader
handjog_probe(safety_sees_no_config          safety            config/yaml_reader.h        refused)
handjog_probe(safety_sees_no_safety_yaml     safety            safety/safety_config_yaml.h refused)
# the network client and server sit above the traces, in the same folder
handjog_probe(hand_sees_no_hand_net          hand              hand/leap_websocket_source.h refused)
# the scenario layer's four targets, bottom to top
handjog_probe(scenario_loop_sees_no_monitors scenario_loop     scenario/monitors.h         refused)
handjog_probe(monitors_see_no_report         scenario_monitors scenario/scenario_plots.h   refused)
handjog_probe(report_sees_no_runner          scenario_report   scenario/runner.h           refused)
handjog_probe(runner_sees_no_fuzz            scenario          scenario/fuzz.h             refused)
# EGM's codec and socket know no robot backend nor LabComm, and nothing of EGM (its
# protobuf messages least of all) reaches the control stack's API
handjog_probe(egm_sees_no_backend            egm               backend/robot_backend.h     refused)
handjog_probe(egm_sees_no_labcomm            egm               labcomm/codec.h             refused)
handjog_probe(labcomm_sees_no_egm            labcomm           egm/udp_socket.h            refused)
handjog_probe(stack_sees_no_egm              stack             egm/egm_codec.h             refused)
handjog_probe(stack_sees_no_egm_messages     stack             egm/egm.pb.h                refused)
# the run log sits below the scenario layer that feeds it and outside the cycle
handjog_probe(log_sees_no_scenario           log               scenario/mcap_observer.h    refused)
handjog_probe(log_sees_no_render             log               render/image.h              refused)
handjog_probe(log_sees_no_backend            log               backend/robot_backend.h     refused)
handjog_probe(stack_sees_no_log              stack             log/mcap_writer.h           refused)
# and sees what it links (so the refusals above are not a broken include path)
handjog_probe(safety_sees_kinematics         safety            kinematics/robot_model.h    builds)
handjog_probe(stack_sees_safety              stack             safety/safety_filter.h      builds)
handjog_probe(safety_yaml_sees_safety        safety_yaml       safety/safety_config_yaml.h builds)
handjog_probe(hand_net_sees_hand             hand_net          hand/leap_websocket_source.h builds)
handjog_probe(fuzz_sees_runner               scenario_fuzz     scenario/runner.h           builds)
handjog_probe(egm_sees_core                  egm               core/motion.h               builds)
handjog_probe(backend_sees_egm               backend           egm/egm_codec.h             builds)
handjog_probe(log_sees_core                  log               core/types.h                builds)
handjog_probe(scenario_report_sees_log       scenario_report   log/mcap_writer.h           builds)
