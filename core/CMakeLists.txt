# One folder per pipeline stage, one static library per folder; each stage
# links only the stages before it (DESIGN.md §2).
add_subdirectory(geom)
add_subdirectory(mesh)
foreach(stage io validate topology sizing boundary front quality chamber residual smooth flatten pipeline)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
