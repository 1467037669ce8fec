# The tool is a thin shell over the whole library: it needs every module (GRAINSHAPE_MODULES at its default).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TBB REQUIRED) # --jobs bounds every thread of a run (tbb::global_control)
add_executable(grainshape_cli main.cpp commands.cpp info_command.cpp convert_command.cpp convert_particles.cpp inputs.cpp
  sample_run.cpp report_command.cpp report_html.cpp sample_plots.cpp svg_chart.cpp
  roughness_command.cpp clump_command.cpp export_command.cpp fidelity_command.cpp)
set_target_properties(grainshape_cli PROPERTIES OUTPUT_NAME grainshape RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_compile_options(grainshape_cli PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(grainshape_cli PRIVATE GRAINSHAPE_VERSION="${PROJECT_VERSION}")
target_link_libraries(grainshape_cli PRIVATE grainshape::core grainshape::form grainshape::roundness grainshape::roughness
  grainshape::clump grainshape::export grainshape::imaging grainshape::fidelity grainshape::analysis
  CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb)
grainshape_sanitize(grainshape_cli)
install(TARGETS grainshape_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
