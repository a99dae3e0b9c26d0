add_executable(unilight_cli main.cpp cli_common.cpp render_command.cpp compare_command.cpp)
set_target_properties(unilight_cli PROPERTIES OUTPUT_NAME unilight)
target_link_libraries(unilight_cli PRIVATE unilight CLI11::CLI11 PkgConfig::STB)
target_compile_definitions(unilight_cli PRIVATE UNILIGHT_NO_LOADERS)  # TEMP until the loaders land
