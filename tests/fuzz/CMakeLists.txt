# libFuzzer targets (issue 13): each <name>_fuzz.cpp defines LLVMFuzzerTestOneInput over one
# parser's narrowest text/bytes entry point; corpus/<name>/ is its seed corpus.
# With TGF_FUZZ (clang; tools/fuzz builds build-fuzz/) they link libFuzzer and every library is
# instrumented; otherwise fuzz_replay.cpp's main replays the corpus, and CTest runs that replay
# (labels fuzz_corpus and sanitize) so every seed and past crash stays a regression test.
# The corpus replays run in the sanitizer pass (tgf_sanitize_suites builds this folder).
set_property(DIRECTORY APPEND PROPERTY LABELS sanitize)
file(GLOB TGF_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(src ${TGF_FUZZ_SOURCES})
  get_filename_component(target ${src} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" name ${target})
  add_executable(${target} ${src})
  # Only the library the parser lives in, so a target builds without the rest.
  if(name MATCHES "^dis_")
    target_link_libraries(${target} PRIVATE tgf::dis tgf::core)
  elseif(name MATCHES "^(fleet_loader|nav_database|bada_loader)$")
    target_link_libraries(${target} PRIVATE tgf::adm tgf::core)
  else()
    target_link_libraries(${target} PRIVATE tgf::server tgf::adm tgf::dis tgf::core)
  endif()
  tgf_enable_warnings(${target})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(TGF_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    add_test(NAME fuzz_corpus_${name} COMMAND ${target} -runs=0 ${corpus})
  else()
    target_sources(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_replay.cpp)
    add_test(NAME fuzz_corpus_${name} COMMAND ${target} ${corpus})
  endif()
  set_tests_properties(fuzz_corpus_${name} PROPERTIES LABELS "fuzz_corpus;sanitize")
endforeach()
