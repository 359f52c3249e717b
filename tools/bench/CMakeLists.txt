# tgf-bench: the server's tick under a synthetic traffic mix, fast time or paced (issue 5).
add_executable(tgf-bench main.cpp traffic_mix.cpp dis_sink.cpp tick_plot.cpp soak.cpp
  resident_memory.cpp)
target_link_libraries(tgf-bench PRIVATE tgf::server CLI11::CLI11)
target_compile_definitions(tgf-bench PRIVATE TGF_FLEET_DIR="${PROJECT_SOURCE_DIR}/config/aircraft"
  TGF_DIS_ENTITY_TYPES_FILE="${PROJECT_SOURCE_DIR}/config/dis_entity_types.yaml")
tgf_enable_warnings(tgf-bench)
