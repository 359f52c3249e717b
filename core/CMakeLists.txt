# The core both adm and dis build on: SI units and conversions, the one error type, WGS-84 earth,
# the size-limited input file reader every loader uses.
add_library(tgf_core STATIC earth.cpp input_file.cpp)
add_library(tgf::core ALIAS tgf_core)
tgf_export_folder(tgf_core PUBLIC core)
target_link_libraries(tgf_core PUBLIC Eigen3::Eigen)
tgf_enable_warnings(tgf_core)

# The one YAML reading helper of every loader (adm's fleet and nav data, the server's config and
# scenarios); a separate target so that dis, which links tgf::core, does not get yaml-cpp.
add_library(tgf_yaml STATIC yaml_reader.cpp)
add_library(tgf::yaml ALIAS tgf_yaml)
target_link_libraries(tgf_yaml PUBLIC tgf::core yaml-cpp)
tgf_enable_warnings(tgf_yaml)
