# Tests of the documentation and of the product's text (no C++: scripts in tools/).
find_program(MEMSHELL_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

# The scanner's patterns: every line of hits.txt must match, no line of clean.txt may.
add_test(NAME provenance_patterns_find_every_sample
  COMMAND ${MEMSHELL_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/check-provenance
          --root ${PROJECT_SOURCE_DIR} --every-line tests/docs/provenance_samples/hits.txt)
add_test(NAME provenance_patterns_leave_physics_alone
  COMMAND ${MEMSHELL_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/check-provenance
          --root ${PROJECT_SOURCE_DIR} tests/docs/provenance_samples/clean.txt)

# The product (src, include, tests, tools, cases, docs, README.md, CMakeLists.txt) holds no
# account of how it was made: `tools/check-provenance --count` prints any hit per folder.
add_test(NAME provenance
  COMMAND ${MEMSHELL_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/check-provenance
          --root ${PROJECT_SOURCE_DIR})
set_tests_properties(provenance provenance_patterns_find_every_sample
  provenance_patterns_leave_physics_alone PROPERTIES LABELS "integration;docs")

# docs/reference/command-line.md is the binary's own --help of every command.
add_test(NAME cli_reference
  COMMAND ${MEMSHELL_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/cli-reference
          --exe $<TARGET_FILE:memshell> --check)
set_tests_properties(cli_reference PROPERTIES LABELS "integration;docs")

# README.md's first run: every command runs and the numbers it quotes are the binary's.
add_test(NAME readme_commands
  COMMAND ${MEMSHELL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands_test.py
          ${PROJECT_SOURCE_DIR} $<TARGET_FILE:memshell>)
set_tests_properties(readme_commands PROPERTIES LABELS "validation;docs" TIMEOUT 900)

# docs/reference/output-files.md names every field and file that `memshell run` writes.
add_test(NAME output_files_reference
  COMMAND ${MEMSHELL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/output_files_test.py
          ${PROJECT_SOURCE_DIR} $<TARGET_FILE:memshell>)
set_tests_properties(output_files_reference PROPERTIES LABELS "integration;docs")

# docs/reference/exit-codes.md: every example's exit code and message are the binary's.
add_test(NAME exit_codes_reference
  COMMAND ${MEMSHELL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/exit_codes_test.py
          ${PROJECT_SOURCE_DIR} $<TARGET_FILE:memshell>)
set_tests_properties(exit_codes_reference PROPERTIES LABELS "integration;docs")

# Relative links of README.md and docs/ resolve.
add_test(NAME docs_links
  COMMAND ${MEMSHELL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/links_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_links PROPERTIES LABELS "integration;docs")

# docs/validation.md is what the last run of the validation tests recorded: run after them
# (the cleanup of their fixture), it fails on a record without its row or with other digits.
add_test(NAME validation_report_current
  COMMAND ${MEMSHELL_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/validation-report --check
          --records ${PROJECT_BINARY_DIR}/validation/records.jsonl
          --page ${PROJECT_SOURCE_DIR}/docs/validation.md)
set_tests_properties(validation_report_current PROPERTIES LABELS "validation;docs"
  FIXTURES_CLEANUP validation_records)

# The tutorials: every ```sh test block runs and the numbers the page states are the binary's.
foreach(page demo vesicles tether piezo budding constriction reconstruction)
  add_test(NAME tutorial_${page}
    COMMAND ${MEMSHELL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tutorial_commands_test.py
            ${PROJECT_SOURCE_DIR} $<TARGET_FILE:memshell> docs/tutorials/${page}.md)
endforeach()
# The Piezo page (about 8 s) is the quick set's tutorial check: integration. The others run
# whole cases (the demo's refined disk, the tube's bifurcation, the imported vesicle, the
# vesicles, the tether, the bud: 20-140 s each): validation.
set_tests_properties(tutorial_piezo PROPERTIES LABELS "integration;docs" TIMEOUT 900)
set_tests_properties(tutorial_demo tutorial_reconstruction tutorial_constriction
  tutorial_vesicles tutorial_tether tutorial_budding
  PROPERTIES LABELS "validation;docs" TIMEOUT 1800)

# tools/validation-report itself: --check can fail (a changed digit, a record without a row).
add_test(NAME validation_report_tool
  COMMAND ${MEMSHELL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/validation_report_test.py
          ${PROJECT_SOURCE_DIR})
set_tests_properties(validation_report_tool PROPERTIES LABELS "integration;docs")

# The tutorial test itself fails a page whose number, text or commands are wrong.
add_test(NAME tutorial_commands_selftest
  COMMAND ${MEMSHELL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tutorial_commands_selftest.py
          ${PROJECT_SOURCE_DIR})
set_tests_properties(tutorial_commands_selftest PROPERTIES LABELS "integration;docs")
