# The layer check (tools/check-layers.cmake) against small trees: one whose includes all go the
# allowed way must pass; each wrong-way include must fail with a message naming the file and the
# header. Usage: cmake -DCHECKER=<tools/check-layers.cmake> -DWORK=<scratch dir> -P <this file>
cmake_minimum_required(VERSION 3.25)

# Writes a tree under WORK/<name> whose files hold the given includes: "file=header;...".
function(make_tree name)
  set(root "${WORK}/${name}")
  file(REMOVE_RECURSE "${root}")
  foreach(pair IN LISTS ARGN)
    string(REPLACE "=" ";" parts "${pair}")
    list(GET parts 0 file)
    list(GET parts 1 header)
    file(APPEND "${root}/${file}" "#include \"${header}\"\n#include <vector>\n")
  endforeach()
endfunction()

function(run_checker name result output)
  execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${WORK}/${name} -P ${CHECKER}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${result} ${rc} PARENT_SCOPE)
  set(${output} "${out}${err}" PARENT_SCOPE)
endfunction()

set(good
  "core/a.h=core/b.h" "core/cuda/k.cu=core/a.h" "core/cpu/c.cpp=core/a.h"
  "io/x.cpp=core/a.h" "io/falcon/f.cpp=io/x.h"
  "render/r.h=core/a.h" "render/cuda/v.cu=core/cuda/k.h" "render/cuda/w.cu=render/r.h"
  "backends/b.cpp=core/cuda/k.h"
  "app/m.cpp=io/x.h" "app/n.cpp=render/r.h" "app/o.cpp=backends/b.h" "app/p.cpp=core/a.h"
  "analysis/e.cpp=io/x.h" "analysis/f.cpp=core/a.h" "sweep/s.cpp=analysis/e.h"
  "sweep/t.cpp=io/x.h" "app/q.cpp=sweep/s.h" "app/r.cpp=analysis/e.h"
  "render/q.cpp=local.h")
make_tree(good ${good})
run_checker(good rc out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "a tree of allowed includes was rejected:\n${out}")
endif()

set(bad_cases
  "render/r.h=io/scenario.h"
  "core/a.h=render/r.h"
  "core/b.cpp=core/cuda/cuda_backend.h"
  "io/x.cpp=render/r.h"
  "io/y.cpp=core/cuda/k.h"
  "render/s.cpp=render/cuda/v.h"
  "app/m.cpp=render/cuda/cuda_volume.h"
  "app/n.cpp=core/cuda/cuda_backend.h"
  "backends/b.cpp=io/x.h"
  "core/c.h=app/run_loop.h"
  "analysis/g.cpp=render/r.h"
  "analysis/h.cpp=sweep/s.h"
  "sweep/u.cpp=backends/b.h"
  "io/z.cpp=analysis/e.h"
  "core/d.h=sweep/s.h")
set(index 0)
foreach(bad IN LISTS bad_cases)
  math(EXPR index "${index} + 1")
  make_tree(bad${index} ${good} "${bad}")
  run_checker(bad${index} rc out)
  string(REPLACE "=" ";" parts "${bad}")
  list(GET parts 0 file)
  list(GET parts 1 header)
  if(rc EQUAL 0)
    message(FATAL_ERROR "${file} including \"${header}\" passed the layer check:\n${out}")
  endif()
  string(FIND "${out}" "${file}: includes \"${header}\"" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the message for ${file} including \"${header}\" does not name both:\n${out}")
  endif()
  string(FIND "${out}" "1 include(s) cross" one)
  if(one EQUAL -1)
    message(FATAL_ERROR "expected exactly one violation for ${file} -> ${header}:\n${out}")
  endif()
endforeach()

make_tree(not_a_tree "render/r.h=io/x.h")
file(REMOVE_RECURSE "${WORK}/not_a_tree/core")
run_checker(not_a_tree rc out)
if(rc EQUAL 0)
  message(FATAL_ERROR "a folder without core/ passed as a source tree:\n${out}")
endif()
message("check-layers: the allowed tree passes, ${index} wrong-way includes each fail")
