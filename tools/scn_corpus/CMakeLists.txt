# tgf-scn-corpus: runs every BlueSky .scn of a folder as tgf-server loads it and prints the
# figures (files, loaded, flying) and the skipped-verb table (docs/bluesky.md).
add_executable(tgf-scn-corpus main.cpp)
target_link_libraries(tgf-scn-corpus PRIVATE tgf::server CLI11::CLI11)
tgf_enable_warnings(tgf-scn-corpus)
