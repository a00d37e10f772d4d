# One libFuzzer target per parser of what users give slipstream (scripts/fuzz.sh runs them). With
# SLIPSTREAM_FUZZ (clang) each links libFuzzer; otherwise each links replay_main.cc and ctest runs
# it over its seed corpus and its regression inputs, so every build checks the inputs that once
# broke a parser. fuzz_invariants.h is the contract each target checks beyond "no crash".
add_custom_target(fuzz_all)

function(slipstream_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_executable(${name}_fuzz ${name}_fuzz.cc fuzz_invariants.cc)
  target_compile_options(${name}_fuzz PRIVATE ${SLIPSTREAM_WARNINGS})
  target_link_libraries(${name}_fuzz PRIVATE ${ARG_DEPS})
  add_dependencies(fuzz_all ${name}_fuzz)
  if(SLIPSTREAM_FUZZ)
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${name}_fuzz PRIVATE replay_main.cc)
    if(SLIPSTREAM_BUILD_TESTS)
      set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
      if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
        list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
      endif()
      add_test(NAME fuzz_replay_${name} COMMAND ${name}_fuzz ${inputs})
    endif()
  endif()
endfunction()

slipstream_fuzz_target(tum_track DEPS slipstream_track)
slipstream_fuzz_target(line_csv DEPS slipstream_raceline)
slipstream_fuzz_target(npc_competition DEPS slipstream_sim)
slipstream_fuzz_target(npc_map DEPS slipstream_sim)
slipstream_fuzz_target(lanelet2 DEPS slipstream_track)
slipstream_fuzz_target(scenario_yaml DEPS slipstream_io)
slipstream_fuzz_target(vehicle_yaml DEPS slipstream_io)
slipstream_fuzz_target(config_yaml DEPS slipstream_race)
