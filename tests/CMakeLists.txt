find_package(GTest REQUIRED)
include(GoogleTest)

# tgf_add_test_suite(name dir libs...): one GoogleTest binary per folder of *_test.cpp files.
function(tgf_add_test_suite name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  file(GLOB helpers CONFIGURE_DEPENDS ${dir}/*_support.cpp)
  add_executable(${name} ${sources} ${helpers})
  if(TGF_UNITY_TESTS)
    # Eight test files per translation unit: GoogleTest's, Eigen's and Asio's headers and
    # templates are compiled once per batch, not once per file (a third to half less time for
    # the suites). File-local names (anonymous namespaces) must be unique within the folder.
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gmock GTest::gtest_main)
  # The suites' shared helpers: "tests/support/x.h"; library headers come with the libraries.
  tgf_export_folder(${name} PRIVATE tests)
  target_compile_definitions(${name} PRIVATE
    TGF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TGF_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  tgf_enable_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${name}")
endfunction()

# Each folder below tests/ has a CMakeLists.txt that calls tgf_add_test_suite.
file(GLOB TGF_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${TGF_TEST_DIRS})
  # The *_alloc suites count operator new calls by replacing it; AddressSanitizer owns operator
  # new, so they are built only without TGF_SANITIZE.
  if(TGF_SANITIZE AND dir MATCHES "_alloc$")
    continue()
  endif()
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
    list(APPEND TGF_ADDED_TEST_DIRS ${dir})
  endif()
endforeach()

# tgf_sanitize_suites: only what the sanitizer pass runs (tools/test builds it in build-asan
# instead of everything): the executables of each folder whose LABELS include `sanitize`, with
# what they depend on (add_dependencies in the folders).
add_custom_target(tgf_sanitize_suites)
foreach(dir ${TGF_ADDED_TEST_DIRS})
  get_property(labels DIRECTORY ${dir} PROPERTY LABELS)
  if("sanitize" IN_LIST labels)
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(t ${targets})
      get_property(type TARGET ${t} PROPERTY TYPE)
      if(type STREQUAL "EXECUTABLE")
        add_dependencies(tgf_sanitize_suites ${t})
      endif()
    endforeach()
  endif()
endforeach()

# The layering of docs/DESIGN.md, checked on the text of every #include; the self-test plants one
# bad include per rule in a temporary copy and fails unless each is caught.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME layering COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layering.py
                                 --root ${PROJECT_SOURCE_DIR})
  add_test(NAME layering_self_test
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layering.py --self-test)
  set_tests_properties(layering layering_self_test PROPERTIES LABELS "layering")
endif()

# The same boundary at compile time: a translation unit with tgf::dis's include directories
# cannot find an adm header (built only by this test).
add_library(tgf_layering_probe OBJECT EXCLUDE_FROM_ALL
            ${CMAKE_CURRENT_SOURCE_DIR}/layering/dis_includes_adm_probe.cpp)
target_link_libraries(tgf_layering_probe PRIVATE tgf::dis)
add_test(NAME layering_dis_cannot_include_adm
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target tgf_layering_probe)
set_tests_properties(layering_dis_cannot_include_adm PROPERTIES
                     PASS_REGULAR_EXPRESSION "adm/aircraft.h: No such file or directory"
                     LABELS "layering")
