# libFuzzer targets (MEMSHELL_FUZZ=ON, a compiler with -fsanitize=fuzzer: clang): the case
# parser and one mesh reader per format, on the stage libraries compiled with the fuzzer's
# coverage and AddressSanitizer + UndefinedBehaviorSanitizer (top-level CMakeLists.txt).
# tools/fuzz builds them (preset fuzz) and runs each, seeded from tests/fuzz/corpus.
add_executable(fuzz_case_parser case_parser_fuzz.cpp)
target_link_libraries(fuzz_case_parser PRIVATE memshell_model)
target_link_options(fuzz_case_parser PRIVATE -fsanitize=fuzzer)
set(_memshell_fuzz_targets fuzz_case_parser)
foreach(format obj stl off ply)
  add_executable(fuzz_mesh_${format} mesh_reader_fuzz.cpp)
  target_compile_definitions(fuzz_mesh_${format} PRIVATE MEMSHELL_FUZZ_EXTENSION=".${format}")
  target_link_libraries(fuzz_mesh_${format} PRIVATE memshell_mesh_io)
  target_link_options(fuzz_mesh_${format} PRIVATE -fsanitize=fuzzer)
  list(APPEND _memshell_fuzz_targets fuzz_mesh_${format})
endforeach()
add_custom_target(memshell_fuzz DEPENDS ${_memshell_fuzz_targets})
