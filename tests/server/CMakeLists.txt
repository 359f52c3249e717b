# The simulation's parts alone (traffic, DIS output, exercise-control listener), the verbs' handlers
# on a narrow context, the command table applied example by example; and the control protocol:
# argument parsers, command table, parser, replies, queue, scenario scripts,
# the loopback control server and tgf-pilot. Every test here takes untrusted input, so the whole
# suite also runs under AddressSanitizer + UBSan (label sanitize).
set_property(DIRECTORY PROPERTY LABELS sanitize)
tgf_add_test_suite(tgf_server_tests ${CMAKE_CURRENT_SOURCE_DIR} tgf::server)
# Random-byte fuzzing of the splitter, the parser and the scenario reader (fixed seeds).
tgf_add_test_suite(tgf_server_fuzz_tests ${CMAKE_CURRENT_SOURCE_DIR}/fuzz tgf::server)
# pilot_test.cpp runs the real tgf-pilot.
if(TARGET tgf_server_tests AND TARGET tgf-pilot)
  add_dependencies(tgf_server_tests tgf-pilot)
endif()
# tgf-scn-corpus on the BlueSky corpus written for tgf (tests/data/bluesky, its nav data in
# BlueSky's formats; docs/bluesky.md): every file loads and every one flies 30 s.
# It reads untrusted .scn files, so it runs in the sanitizer pass too: tgf_server_tests (built
# by tgf_sanitize_suites) brings it.
if(TARGET tgf-scn-corpus)
  if(TARGET tgf_server_tests)
    add_dependencies(tgf_server_tests tgf-scn-corpus)
  endif()
  add_test(NAME scn_corpus_tool
           COMMAND tgf-scn-corpus ${PROJECT_SOURCE_DIR}/tests/data/bluesky
                   --navdata ${PROJECT_SOURCE_DIR}/tests/data/bluesky/navdata --fly 30 --list)
  set_tests_properties(scn_corpus_tool PROPERTIES
                       PASS_REGULAR_EXPRESSION "files=14 loaded=14 flying=14\n"
                       FAIL_REGULAR_EXPRESSION "not flying" LABELS "tgf_server_tests")
endif()
