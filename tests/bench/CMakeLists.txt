# tgf-bench as a user runs it: the last-line contracts, determinism of the traffic mix, errors.
tgf_add_test_suite(tgf_bench_tool_tests ${CMAKE_CURRENT_SOURCE_DIR})
# The 2-hour soak (issue 13): 500 aircraft, not the 24-hour run's 10,000, so that it ends in
# about 3 minutes on a loaded 2-core machine; tools/soak runs the long one. Label `soak`.
if(TARGET tgf-bench)
  add_test(NAME soak_2h COMMAND tgf-bench --soak --aircraft 500 --duration 7200
           --soak-sample 900 --no-dis)
  set_tests_properties(soak_2h PROPERTIES LABELS soak TIMEOUT 900
                       PASS_REGULAR_EXPRESSION "soak result=PASS")
endif()
