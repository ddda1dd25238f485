# `cmake --install build --prefix P`: the core, tracker, planner and sim libraries, their headers
# (P/include/sidestep/<module>/*.hpp) and sidestepConfig.cmake with the targets
# sidestep::core, sidestep::tracker, sidestep::planner and sidestep::sim.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(_sidestep_libs sidestep_core sidestep_tracker sidestep_planner sidestep_sim)
foreach(_lib core tracker planner sim)
  set_target_properties(sidestep_${_lib} PROPERTIES EXPORT_NAME ${_lib})
  add_library(sidestep::${_lib} ALIAS sidestep_${_lib})
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/${_lib} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sidestep
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(TARGETS ${_sidestep_libs} EXPORT sidestepTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
set(_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/sidestep)
install(EXPORT sidestepTargets NAMESPACE sidestep:: DESTINATION ${_cmake_dir})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/sidestepConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/sidestepConfig.cmake INSTALL_DESTINATION ${_cmake_dir})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/sidestepConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/sidestepConfig.cmake ${CMAKE_BINARY_DIR}/sidestepConfigVersion.cmake
        DESTINATION ${_cmake_dir})
