# bench/: wires sim, tracker and planner into trials, experiments and the CLI, as layers
# (docs/design.md): each directory is one target and links only the layers below it;
# cmake/check_layering.cmake fails the build on an include from a layer not linked.
sidestep_module(sidestep_io bench/io sidestep_core nlohmann_json::nlohmann_json Threads::Threads)
sidestep_module(sidestep_snapshot bench/snapshot sidestep_core sidestep_planner)
sidestep_module(sidestep_render bench/render sidestep_snapshot sidestep_io PkgConfig::OSMESA PNG::PNG ZLIB::ZLIB)
sidestep_module(sidestep_params bench/params sidestep_sim sidestep_tracker sidestep_planner
                nlohmann_json::nlohmann_json)
sidestep_module(sidestep_trial bench/trial sidestep_params sidestep_snapshot)
sidestep_module(sidestep_logs bench/logs sidestep_trial sidestep_io)
sidestep_module(sidestep_experiment bench/experiment sidestep_logs sidestep_render Threads::Threads)
target_compile_definitions(sidestep_experiment PUBLIC
  SIDESTEP_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SIDESTEP_VERSION="${PROJECT_VERSION}")
# Scene fixtures shared by the tests and the benchmarks.
sidestep_module(sidestep_fixtures bench/fixtures sidestep_core)

file(GLOB _cli CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(sidestep ${_cli})
target_link_libraries(sidestep PRIVATE sidestep_experiment CLI11::CLI11)
sidestep_layer(sidestep bench/cli sidestep_experiment CLI11::CLI11)
set_target_properties(sidestep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

file(GLOB _bm CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/*.cpp)
add_executable(sidestep_bench ${_bm})
target_link_libraries(sidestep_bench PRIVATE sidestep_experiment sidestep_fixtures benchmark::benchmark)
sidestep_layer(sidestep_bench bench/benchmarks sidestep_experiment sidestep_fixtures benchmark::benchmark)
set_target_properties(sidestep_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
