# bench/: wires sim, tracker and planner into trials, experiments and the CLI.
sidestep_module(sidestep_render bench/render PkgConfig::OSMESA PNG::PNG Eigen3::Eigen
                nlohmann_json::nlohmann_json)
# bench/params: the params archives (listing, JSON, schema) and the presets.
sidestep_module(sidestep_params bench/params sidestep_sim sidestep_tracker sidestep_planner
                nlohmann_json::nlohmann_json)
sidestep_module(sidestep_bench_lib bench sidestep_params sidestep_sim sidestep_tracker sidestep_planner sidestep_render
                nlohmann_json::nlohmann_json Threads::Threads)
get_target_property(_bench_type sidestep_bench_lib TYPE)
if(_bench_type STREQUAL "INTERFACE_LIBRARY")
  set(_scope INTERFACE)
else()
  set(_scope PUBLIC)
endif()
target_compile_definitions(sidestep_bench_lib ${_scope}
  SIDESTEP_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SIDESTEP_VERSION="${PROJECT_VERSION}")

file(GLOB _cli CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(sidestep ${_cli})
target_link_libraries(sidestep PRIVATE sidestep_bench_lib CLI11::CLI11)
set_target_properties(sidestep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

file(GLOB _bm CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/*.cpp)
add_executable(sidestep_bench ${_bm})
target_link_libraries(sidestep_bench PRIVATE sidestep_bench_lib benchmark::benchmark)
set_target_properties(sidestep_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
