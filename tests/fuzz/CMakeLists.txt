# Fuzz targets, one in-process harness per parser (issue 13). The engine is libFuzzer when
# SIDESTEP_LIBFUZZER is ON (clang; scripts/fuzz.sh configures it), else the built-in
# seeded mutation driver (driver.cpp), so every build has them. Each target's regression
# corpus (corpus/NAME: crafted inputs and every crasher found) replays as a CTest test.
option(SIDESTEP_LIBFUZZER "link the fuzz targets with libFuzzer (needs clang)" OFF)

add_library(sidestep_fuzz_input STATIC fuzz_input.cpp)
target_include_directories(sidestep_fuzz_input PUBLIC ${CMAKE_SOURCE_DIR})

set(_fuzz_libs_scenario sidestep_sim)
foreach(t leg_tracker carmen record)
  set(_fuzz_libs_${t} sidestep_logs)
endforeach()
set(_fuzz_libs_trials sidestep_experiment)
sidestep_layer(fuzz_targets tests/fuzz sidestep_sim sidestep_logs sidestep_experiment)

foreach(t scenario leg_tracker carmen record trials)
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  if(SIDESTEP_LIBFUZZER)
    target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(fuzz_${t} PRIVATE driver.cpp)
  endif()
  target_link_libraries(fuzz_${t} PRIVATE sidestep_fuzz_input ${_fuzz_libs_${t}})
  set_target_properties(fuzz_${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_test(NAME fuzz/${t}_regression_corpus
           COMMAND fuzz_${t} -runs=0 -timeout=1 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
endforeach()
