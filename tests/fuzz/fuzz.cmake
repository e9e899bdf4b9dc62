# fuzz.cmake - the fuzz targets (tests/fuzz/, share/doc/fuzzing.md).
# Every build: fuzz_replay, a deterministic corpus replay with fixed-seed
# mutants, run by ctest (also in the ASan/UBSan build).  Optional
# (-DBALLAST_FUZZ=ON with CC=clang): fuzz_ballast, a libFuzzer binary.
set(FUZZ_DIR ${CMAKE_CURRENT_LIST_DIR})
add_executable(fuzz_replay ${FUZZ_DIR}/fuzz_replay.c ${FUZZ_DIR}/fuzz_targets.c)
target_include_directories(fuzz_replay PRIVATE ${FUZZ_DIR} ${CMAKE_SOURCE_DIR}/src/lua)
target_link_libraries(fuzz_replay PRIVATE ballast_lua)
# the presets seed the model-file corpus too
add_test(NAME fuzz_replay COMMAND fuzz_replay -n 40 model ${FUZZ_DIR}/corpus/model ${CMAKE_SOURCE_DIR}/share/ballast/models
         csv ${FUZZ_DIR}/corpus/csv plugin ${FUZZ_DIR}/corpus/plugin)
set_tests_properties(fuzz_replay PROPERTIES TIMEOUT 600)

option(BALLAST_FUZZ "Build the libFuzzer target fuzz_ballast (needs clang)" OFF)
if(BALLAST_FUZZ)
  add_executable(fuzz_ballast ${FUZZ_DIR}/fuzz_targets.c)
  target_include_directories(fuzz_ballast PRIVATE ${FUZZ_DIR} ${CMAKE_SOURCE_DIR}/src/lua)
  target_compile_options(fuzz_ballast PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_ballast PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_ballast PRIVATE ballast_lua)
endif()
