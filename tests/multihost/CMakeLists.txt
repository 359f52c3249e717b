# Several tgf-server processes as one DIS exercise (issue 16): the partition rule and the shared
# clock alone, the partitions' traces against one process's, tgf-router on loopback, and three
# servers, a router and a receiver in Linux network namespaces (root only; skipped with a
# message otherwise). Labelled multihost, not sanitize: the Release pass of tools/test runs it,
# the AddressSanitizer pass does not (real processes on a real clock).
tgf_add_test_suite(tgf_multihost_tests ${CMAKE_CURRENT_SOURCE_DIR} tgf::server
                   tgf::dis tgf::adm tgf::GeographicLib)
if(TARGET tgf_multihost_tests)
  target_sources(tgf_multihost_tests PRIVATE
                 ${PROJECT_SOURCE_DIR}/tests/integration/server_process_support.cpp)
  add_dependencies(tgf_multihost_tests tgf-server tgf-router)
  set_property(DIRECTORY APPEND PROPERTY LABELS multihost)
endif()
