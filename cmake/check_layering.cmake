# cmake -DSOURCE_DIR=... -DLAYERS_FILE=BUILD/layers.cmake -P cmake/check_layering.cmake
# Fails (exit 1, one line per finding) when a source of a layer:
#  - includes a project header of a layer its target does not link (directly or through
#    what it links), or a header outside every layer (headers under tests/ only from tests);
#  - includes a package's header (Box2D, OSMesa, yaml-cpp, ...) its target does not link;
# or when a target links a project layer none of its sources includes.
cmake_minimum_required(VERSION 3.25)
include(${LAYERS_FILE})

# Package headers, by include prefix, and the imported target that provides them.
set(_packages
  "Eigen/=Eigen3::Eigen" "box2d/=box2d::box2d" "yaml-cpp/=yaml-cpp" "nlohmann/=nlohmann_json::nlohmann_json"
  "GL/=PkgConfig::OSMESA" "png.h=PNG::PNG" "zlib.h=ZLIB::ZLIB" "CLI/=CLI11::CLI11"
  "benchmark/=benchmark::benchmark" "catch2/=Catch2::Catch2")

set(_findings "")
foreach(_layer IN LISTS LAYERS)
  set(_dir ${DIR_${_layer}})
  set(_included_layers "")
  file(GLOB _files ${SOURCE_DIR}/${_dir}/*.cpp ${SOURCE_DIR}/${_dir}/*.hpp)
  foreach(_file IN LISTS _files)
    file(RELATIVE_PATH _rel ${SOURCE_DIR} ${_file})
    file(STRINGS ${_file} _lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
    foreach(_line IN LISTS _lines)
      if(_line MATCHES "include[ \t]*\"([^\"]+)\"")
        set(_header ${CMAKE_MATCH_1})
        get_filename_component(_hdir ${_header} DIRECTORY)
        if(_hdir STREQUAL "")
          continue()  # beside the including file: its own layer
        endif()
        set(_owner "")
        foreach(_other IN LISTS LAYERS)
          if(DIR_${_other} STREQUAL _hdir)
            set(_owner ${_other})
          endif()
        endforeach()
        if(_owner STREQUAL "")
          if(NOT (_hdir MATCHES "^tests(/|$)" AND _dir MATCHES "^tests/"))
            list(APPEND _findings "${_rel}: includes \"${_header}\", which is in no layer")
          endif()
        elseif(DIR_${_owner} MATCHES "^tests/" AND _dir MATCHES "^tests/")
          # test helpers (headers under tests/) serve every test
        elseif(NOT _owner IN_LIST CLOSURE_${_layer})
          list(APPEND _findings "${_rel}: includes \"${_header}\" of ${_owner}, which ${_layer} does not link")
        else()
          list(APPEND _included_layers ${_owner})
        endif()
      elseif(_line MATCHES "include[ \t]*<([^>]+)>")
        set(_header ${CMAKE_MATCH_1})
        foreach(_pair IN LISTS _packages)
          string(REPLACE "=" ";" _pair "${_pair}")
          list(GET _pair 0 _prefix)
          list(GET _pair 1 _package)
          string(FIND "${_header}" "${_prefix}" _at)
          if(_at EQUAL 0 AND NOT _package IN_LIST CLOSURE_${_layer})
            list(APPEND _findings "${_rel}: includes <${_header}> of ${_package}, which ${_layer} does not link")
          endif()
        endforeach()
      endif()
    endforeach()
  endforeach()
  foreach(_dep IN LISTS DEPS_${_layer})
    if(_dep IN_LIST LAYERS AND NOT _dep IN_LIST _included_layers)
      list(APPEND _findings "${_layer} links ${_dep} but none of ${_dir}/ includes it")
    endif()
  endforeach()
endforeach()

if(_findings)
  list(JOIN _findings "\n  " _text)
  message(FATAL_ERROR "layering: the includes do not match the link dependencies:\n  ${_text}")
endif()
list(LENGTH LAYERS _n)
message(STATUS "layering: ${_n} layers, every include matches its target's links")
