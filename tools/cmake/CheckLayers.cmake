# Fails when an engine file includes a header of a layer above its own (docs/design.md, "Layers").
# Run by the build (engine/CMakeLists.txt) as: cmake -DROOT=<source dir> -DSTAMP=<file> -P CheckLayers.cmake
# Each layer lists the include prefixes it may use; a quoted include is checked by its first path
# component ("frame/gpu_scene.h" -> frame), shaders/ by its first two.
cmake_minimum_required(VERSION 3.25)
set(core core shaders/common)
set(graph ${core} graph)
set(scene ${core} scene)
set(io ${core} io)
set(vk ${core} graph vk)
set(frame ${vk} scene frame)
set(passes ${frame} passes shaders/embedded.h)
set(render ${passes} render)
set(api ${render} api tavs)
set(public tavs)

set(layer_dirs
  engine/src/core core  engine/src/graph graph  engine/src/scene scene  engine/src/io io  engine/src/vk vk
  engine/src/frame frame  passes passes  engine/src/render render  engine/src/api api  engine/include/tavs public
  shaders/common core)

set(violations "")
list(LENGTH layer_dirs n)
math(EXPR last "${n} - 1")
foreach(i RANGE 0 ${last} 2)
  math(EXPR j "${i} + 1")
  list(GET layer_dirs ${i} dir)
  list(GET layer_dirs ${j} layer)
  file(GLOB_RECURSE files "${ROOT}/${dir}/*.h" "${ROOT}/${dir}/*.cpp" "${ROOT}/${dir}/*.inl")
  foreach(f ${files})
    file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include[ \t]+\"")
    foreach(line ${lines})
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]+\"([^\"]+)\".*" "\\1" path "${line}")
      if(NOT path MATCHES "/")
        continue()  # a file next to this one
      endif()
      if(path MATCHES "^shaders/")
        string(REGEX MATCH "^shaders/[^/]+" prefix "${path}")
      else()
        string(REGEX MATCH "^[^/]+" prefix "${path}")
      endif()
      if(NOT prefix IN_LIST ${layer})
        file(RELATIVE_PATH rel ${ROOT} ${f})
        list(APPEND violations "${rel} (layer ${layer}) includes \"${path}\"")
      endif()
    endforeach()
  endforeach()
endforeach()

if(violations)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "include pointing up a layer:\n  ${text}")
endif()
if(STAMP)
  file(WRITE ${STAMP} "layers ok\n")
endif()
