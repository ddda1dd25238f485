# One Catch2 v2 executable per module, from tests/<module>/test_*.cpp; every TEST_CASE
# becomes a CTest test through catch_discover_tests. A test file is named after the stage
# it tests (test_segment.cpp), its TEST_CASEs start with that stage's name.
include(Catch)
add_library(sidestep_catch_main OBJECT catch_main.cpp)
target_link_libraries(sidestep_catch_main PUBLIC Catch2::Catch2)

set(_module_libs_core sidestep_core)
set(_module_libs_sim sidestep_sim)
set(_module_libs_tracker sidestep_tracker sidestep_fixtures)
set(_module_libs_planner sidestep_planner)
set(_module_libs_render sidestep_render)
set(_module_libs_bench sidestep_experiment)

foreach(module core sim tracker planner render bench)
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/test_*.cpp)
  if(_tests)
    add_executable(test_${module} ${_tests} $<TARGET_OBJECTS:sidestep_catch_main>)
    target_link_libraries(test_${module} PRIVATE ${_module_libs_${module}} Catch2::Catch2)
    sidestep_layer(test_${module} tests/${module} ${_module_libs_${module}} Catch2::Catch2)
    target_compile_definitions(test_${module} PRIVATE
      SIDESTEP_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      SIDESTEP_BINARY_DIR="${CMAKE_BINARY_DIR}")
    # A test that cannot run prints "SIDESTEP_SKIP: reason" (tests/skip.hpp): CTest skips it.
    catch_discover_tests(test_${module} TEST_PREFIX "${module}/"
      WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
      PROPERTIES SKIP_REGULAR_EXPRESSION "SIDESTEP_SKIP: ")
  endif()
endforeach()
# The CLI tests run build/sidestep: building test_bench builds it first.
add_dependencies(test_bench sidestep)

# catch_discover_tests splits a test name at ';' into two tests that match nothing (and pass).
add_test(NAME tests/names_have_no_semicolon
  COMMAND ${CMAKE_COMMAND} -DEXECUTABLES=$<TARGET_FILE:test_core>,$<TARGET_FILE:test_sim>,$<TARGET_FILE:test_tracker>,$<TARGET_FILE:test_planner>,$<TARGET_FILE:test_render>,$<TARGET_FILE:test_bench>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_test_names.cmake)
add_subdirectory(fuzz)

# The installed libraries from outside: stage an install, build tests/install/consumer with
# find_package(sidestep) against it and run it.
find_program(_ccache ccache)
add_test(NAME install/find_package_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install/consumer
                 -DWORK_DIR=${CMAKE_BINARY_DIR}/install-test -DLAUNCHER=${_ccache}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_consumer.cmake)

# The README's tables are generated from results/ (scripts/readme-tables.sh); this fails when
# a result changed and the README was not regenerated.
add_test(NAME readme/tables_match_results COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/readme-tables.sh --check)

# The layering check must fail on a tree that breaks it (tests/layering/bad_tree): an include
# of an unlinked layer and of an unlinked package are both reported.
add_test(NAME layering/check_rejects_an_unlinked_include
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/layering/bad_tree
                 -DLAYERS_FILE=${CMAKE_CURRENT_SOURCE_DIR}/layering/bad_layers.cmake
                 -P ${CMAKE_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(layering/check_rejects_an_unlinked_include PROPERTIES
  PASS_REGULAR_EXPRESSION "includes <yaml-cpp/yaml.h> of yaml-cpp, which upper does not link.*includes \"lower/lower.hpp\" of lower, which upper does not link")
