# sidestep_module(NAME DIR [DEPS ...]): a static library from every .cpp directly in DIR.
# Headers are included as "module/file.hpp" from the repository root.
function(sidestep_module name dir)
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${dir}/*.cpp)
  add_library(${name} STATIC ${_srcs})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARGN})
endfunction()
