# One library per stage of the pipeline: mesh files -> TetMesh -> sorter -> projection
# -> integration -> image. Each directory owns its CMakeLists.txt.
foreach(dir core io bricks gl image culling integration render stages reference hapt raycast renderers scene mpi play bench viewer)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
