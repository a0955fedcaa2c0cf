# Surface import (OpenMesh formats behind byte pre-checks, our own MSH 4.1
# reader) and the MSH / VTK / OBJ writers.
add_library(bicameral_io STATIC
  check_off.cpp
  check_ply.cpp
  check_stl.cpp
  clean_obj.cpp
  file_bytes.cpp
  global_nodes.cpp
  read_msh.cpp
  read_openmesh.cpp
  read_surface.cpp
  write_msh.cpp
  write_obj.cpp
  write_vtk.cpp
)
target_link_libraries(bicameral_io PUBLIC bicameral_mesh OpenMeshCore absl::status absl::statusor absl::strings
  absl::str_format)
