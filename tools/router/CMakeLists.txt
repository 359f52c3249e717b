# tgf-router: one control endpoint in front of the tgf-server processes of a partitioned exercise
# (--partition K/N, docs/multi-host.md). It links the server library for the command parser,
# the reply encoding, the session verbs and the partition rule, so it speaks the very protocol.
add_executable(tgf-router main.cpp router.cpp upstream.cpp)
target_link_libraries(tgf-router PRIVATE tgf::server CLI11::CLI11 Threads::Threads)
tgf_enable_warnings(tgf-router)
