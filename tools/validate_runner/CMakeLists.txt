# tgf-validate: flies the seed's chapter 12 verification scenarios and writes their CSV time
# histories (tools/validate renders them with gnuplot).
add_executable(tgf-validate main.cpp)
target_link_libraries(tgf-validate PRIVATE tgf::adm CLI11::CLI11)
target_compile_definitions(tgf-validate PRIVATE TGF_FLEET_DIR="${PROJECT_SOURCE_DIR}/config/aircraft"
                                                 TGF_NAVDATA_DIR="${PROJECT_SOURCE_DIR}/config/navdata")
tgf_enable_warnings(tgf-validate)
