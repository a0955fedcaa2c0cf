# The thin clients, side by side: the C++ CLI (cli/, built as `bicameral`),
# the Python client (python/) and the browser page with its gateway (web/).
add_subdirectory(cli)
add_subdirectory(python)
if(BICAMERAL_WEB)
  add_subdirectory(web)
endif()
