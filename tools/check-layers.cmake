# Checks that every `#include "..."` of one of glasssim's layers names a header of a layer it may
# depend on (docs/architecture.md):
#   app      -> core, io, render, backends, analysis, sweep
#   sweep    -> core, io, analysis (runs a scenario over overrides, gathers tables)
#   analysis -> core, io           (error metrics between runs)
#   backends -> core, core/cuda    (builds the backend a setup asks for)
#   render   -> core               render/cuda -> render, core, core/cuda
#   io       -> core
#   core     -> nothing of ours    core/cuda -> core
# The build already keeps a library from seeing the headers of libraries it does not link; this
# check also covers the backend folders (core/cuda, render/cuda) inside a library's headers.
# Usage: cmake -DROOT=<source tree> -P tools/check-layers.cmake
# Prints every include that crosses a layer the wrong way, then fails when there was one.
cmake_minimum_required(VERSION 3.25)

if(NOT DEFINED ROOT OR NOT IS_DIRECTORY "${ROOT}/core")
  message(FATAL_ERROR "check-layers: ROOT='${ROOT}' is not a glasssim source tree (no core/)")
endif()

set(allowed_app core io render backends analysis sweep app)
set(allowed_sweep core io analysis sweep)
set(allowed_analysis core io analysis)
set(allowed_backends core core_cuda backends)
set(allowed_render_cuda core core_cuda render render_cuda)
set(allowed_render core render)
set(allowed_io core io)
set(allowed_core_cuda core core_cuda)
set(allowed_core core)

# The layer a path relative to ROOT belongs to, or "" for none of ours.
function(layer_of path out)
  set(layer "")
  if(path MATCHES "^core/cuda/")
    set(layer core_cuda)
  elseif(path MATCHES "^render/cuda/")
    set(layer render_cuda)
  elseif(path MATCHES "^(core|io|render|backends|analysis|sweep|app)/")
    set(layer ${CMAKE_MATCH_1})
  endif()
  set(${out} "${layer}" PARENT_SCOPE)
endfunction()

# Folder names as the messages show them.
function(folder_of layer out)
  string(REPLACE "_" "/" folder "${layer}")
  set(${out} "${folder}" PARENT_SCOPE)
endfunction()

set(globs "")
foreach(folder core io render backends analysis sweep app)
  foreach(ext h cpp cu cuh h.in)
    list(APPEND globs "${ROOT}/${folder}/*.${ext}")
  endforeach()
endforeach()
file(GLOB_RECURSE sources RELATIVE "${ROOT}" ${globs})
list(SORT sources)

set(violations 0)
foreach(source IN LISTS sources)
  layer_of("${source}" from)
  file(STRINGS "${ROOT}/${source}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"[^\"]+\"")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]+)\".*$" "\\1" header "${line}")
    layer_of("${header}" to)
    if(to STREQUAL "" OR to IN_LIST allowed_${from})
      continue()
    endif()
    set(may "")
    foreach(layer IN LISTS allowed_${from})
      folder_of(${layer} folder)
      list(APPEND may "${folder}/")
    endforeach()
    list(JOIN may ", " may)
    folder_of(${from} from_folder)
    folder_of(${to} to_folder)
    message("${source}: includes \"${header}\": ${from_folder}/ may not depend on "
            "${to_folder}/ (allowed: ${may})")
    math(EXPR violations "${violations} + 1")
  endforeach()
endforeach()

list(LENGTH sources scanned)
if(violations GREATER 0)
  message(FATAL_ERROR "check-layers: ${violations} include(s) cross a layer the wrong way "
                      "(${scanned} files checked)")
endif()
message("check-layers: ${scanned} files, every include goes the allowed way")
