# libFuzzer targets, one per reader (CF_FUZZ=ON, clang; scripts/fuzz NAME
# SECONDS builds and runs one). Each feeds the fuzzer's bytes to a reader as a
# file's text: a cf::Error is the reader's answer to bad input; anything else
# (a crash, a sanitizer report, another exception) is a finding.
foreach(name svg fold obj scene)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE cf_warnings)
endforeach()
target_link_libraries(fuzz_svg PRIVATE cf_pattern)
target_link_libraries(fuzz_fold PRIVATE cf_pattern)
target_link_libraries(fuzz_obj PRIVATE cf_io)
target_link_libraries(fuzz_scene PRIVATE cf_render)
