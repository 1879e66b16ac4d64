# One target per parser (text formats, the vocabulary and map files) (fuzz_NAME.cpp, seeds in corpus/NAME/; see README.md).
#   -DDFSLAM_FUZZ=ON (clang): libFuzzer executables, run e.g.
#       build-fuzz/fuzz/fuzz_NAME -max_total_time=120 <copy of corpus/NAME>
#   otherwise: each target is linked with replay_main.cpp and ctest replays its seed corpus.
add_custom_target(fuzz_targets)  # builds them all (make test-sanitize)
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${fuzz_sources})
  get_filename_component(name ${src} NAME_WE)
  string(REPLACE "fuzz_" "" corpus ${name})
  if(name STREQUAL "fuzz_map_file" AND DFSLAM_SANITIZE)
    # The map format needs the whole system (slam, net, libtorch) under ASan: a second full build
    # that would double CI's time. Its corpus replays in the normal build (`make test`).
    continue()
  endif()
  if(DFSLAM_FUZZ)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE df::place df::io df::core -fsanitize=fuzzer)
    add_dependencies(fuzz_targets ${name})
  else()
    add_executable(${name} ${src} replay_main.cpp)
    target_link_libraries(${name} PRIVATE df::place df::io df::core)
    add_test(NAME ${name}_corpus COMMAND ${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus})
    set_tests_properties(${name}_corpus PROPERTIES LABELS fuzz)
    add_dependencies(fuzz_targets ${name})
  endif()
  if(name STREQUAL "fuzz_map_file")  # the map format lives in slam (it holds the system's types)
    target_link_libraries(${name} PRIVATE df::slam)
  endif()
endforeach()
