# Fuzz targets (docs/fuzzing.md): each <name>_fuzz.cpp defines LLVMFuzzerTestOneInput for one
# reader. With MPCB_FUZZ (clang): libFuzzer executables fuzz_<name> (`make fuzz` runs them). In
# every other build: fuzz_<name>_inputs runs the same function over the seed corpus and every
# crash input kept in crashes/<name>/, as a test, so a fixed finding stays fixed.
set(fuzz_names configuration scenario results replay commonroad)
set(fuzz_libs_configuration mpcb_sim_mpc)
set(fuzz_libs_scenario mpcb_sim)
set(fuzz_libs_results mpcb_sim mpcb_report)
set(fuzz_libs_replay mpcb_report)
set(fuzz_libs_commonroad mpcb_commonroad)
set(fuzz_sources_results ${PROJECT_SOURCE_DIR}/apps/summary_file.cpp)

foreach(name ${fuzz_names})
  if(MPCB_FUZZ)
    add_executable(fuzz_${name} ${name}_fuzz.cpp ${fuzz_sources_${name}})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${name} PRIVATE ${fuzz_libs_${name}})
  else()
    add_executable(fuzz_${name}_inputs ${name}_fuzz.cpp replay_main.cpp ${fuzz_sources_${name}})
    target_link_libraries(fuzz_${name}_inputs PRIVATE ${fuzz_libs_${name}})
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${name})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${name})
    endif()
    add_test(NAME fuzz.${name}_inputs COMMAND fuzz_${name}_inputs ${inputs})
  endif()
endforeach()
