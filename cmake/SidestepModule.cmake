# sidestep_module(NAME DIR [DEPS ...]): a static library from every .cpp directly in DIR
# (an INTERFACE library while DIR has headers only). Headers are included as
# "module/file.hpp" from the repository root (installed: from include/sidestep).
function(sidestep_module name dir)
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${dir}/*.cpp)
  if(_srcs)
    add_library(${name} STATIC ${_srcs})
    target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
                                             $<INSTALL_INTERFACE:include/sidestep>)
    target_link_libraries(${name} PUBLIC ${ARGN})
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
                                                $<INSTALL_INTERFACE:include/sidestep>)
    target_link_libraries(${name} INTERFACE ${ARGN})
  endif()
endfunction()
