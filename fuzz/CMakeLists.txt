# libFuzzer targets (README, "Fuzzing"). Configured only with -DDRLAB_FUZZ=ON and clang, in a
# build directory of their own (scripts/fuzz.sh: build-fuzz/); `fuzz_targets` builds them and
# the seed writer without the rest of the tree.
function(drlab_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  drlab_fuzz_coverage(${name})
endfunction()

drlab_fuzzer(fuzz_readers drlab_kernel)
drlab_fuzzer(fuzz_mesh drlab_engines drlab_inspect drlab_verify)
drlab_fuzzer(fuzz_verify drlab_kernel drlab_verify)
drlab_fuzzer(fuzz_json_readers drlab_core drlab_verify drlab_suite drlab_search drlab_engines)
target_compile_definitions(fuzz_readers PRIVATE BOOST_ALLOW_DEPRECATED_HEADERS)

add_executable(make_seeds make_seeds.cpp)
target_link_libraries(make_seeds PRIVATE drlab_engines drlab_generators)

add_custom_target(fuzz_targets DEPENDS fuzz_readers fuzz_mesh fuzz_verify fuzz_json_readers make_seeds)
