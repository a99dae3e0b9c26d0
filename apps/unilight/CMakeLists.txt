add_executable(unilight_cli main.cpp cli_common.cpp render_command.cpp compare_command.cpp bench_command.cpp)
set_target_properties(unilight_cli PROPERTIES OUTPUT_NAME unilight)
target_link_libraries(unilight_cli PRIVATE unilight CLI11::CLI11 PkgConfig::STB nlohmann_json::nlohmann_json)
