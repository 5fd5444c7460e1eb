# libFuzzer targets, one per parser (docs/maintainer/testing.md): built with IMRAD_FUZZ=ON
# (clang, in the sanitizer build of scripts/test). Each runs as a bounded ctest (label fuzz,
# FUZZ_SECONDS each) over the seed corpora: data/, and tests/data/fuzz/TARGET, which also
# holds every input a run once found (regression-*). scripts/fuzz runs them for longer.
set(FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs in ctest")
set(FUZZ_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
set(FUZZ_SEEDS ${PROJECT_SOURCE_DIR}/tests/data/fuzz)

function(imrad_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "CORPORA" ${ARGN})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  imrad_target(fuzz_${name})
  target_link_libraries(fuzz_${name} PRIVATE imrad_io imrad_solver imrad_test_headers)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE IMRAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME Fuzz.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz_target.sh $<TARGET_FILE:fuzz_${name}>
                   ${FUZZ_WORK}/${name} ${FUZZ_SECONDS} ${FUZZ_SEEDS}/${name} ${ARG_CORPORA})
    # Bounded by -max_total_time; the margin covers start-up and the final statistics.
  math(EXPR timeout "${FUZZ_SECONDS} + 300")
  set_tests_properties(Fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT ${timeout})
endfunction()

imrad_fuzz_target(scene CORPORA ${PROJECT_SOURCE_DIR}/data/scenes)
imrad_fuzz_target(obj)
imrad_fuzz_target(ies CORPORA ${PROJECT_SOURCE_DIR}/data/photometry)
imrad_fuzz_target(ldt CORPORA ${PROJECT_SOURCE_DIR}/data/photometry)
# The seed state is solved at start-up (fuzz_state.cpp) into this folder.
imrad_fuzz_target(state CORPORA /tmp/imrad_fuzz_state_scene/seed)
