# Fuzz targets (docs/reliability.md). Each FuzzX.cpp defines LLVMFuzzerTestOneInput; Replay.cpp runs
# it over the committed corpus and regression inputs in every build (a ctest test), and with
# -DJUNCTION_FUZZ=ON (clang) each is also linked with libFuzzer as fuzz_<target>.
set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(fuzz_libs_scenario junction::scenario)
set(fuzz_libs_solution junction::scenario nlohmann_json::nlohmann_json)
set(fuzz_libs_results junction::study)
set(fuzz_libs_study junction::study junction::framework)
foreach(target scenario solution results study)
  string(SUBSTRING ${target} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${target} 1 -1 rest)
  set(source ${fuzz_dir}/Fuzz${first}${rest}.cpp)
  add_executable(fuzz_replay_${target} ${source} ${fuzz_dir}/Replay.cpp)
  target_link_libraries(fuzz_replay_${target} PRIVATE junction_warnings ${fuzz_libs_${target}})
  add_test(NAME "fuzz: the ${target} corpus and regression inputs replay cleanly"
           COMMAND fuzz_replay_${target} ${fuzz_dir}/corpus/${target} ${fuzz_dir}/regressions/${target})
  if(JUNCTION_FUZZ)
    add_executable(fuzz_${target} ${source})
    target_link_libraries(fuzz_${target} PRIVATE junction_warnings ${fuzz_libs_${target}})
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
