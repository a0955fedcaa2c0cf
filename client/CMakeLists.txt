# The thin clients, side by side: the C++ CLI (cli/, built as `bicameral`)
# and the browser page with its gateway (web/). The Python package (python/)
# is built and installed by pip, not by CMake: tests/python installs it into
# a virtual environment and tests it there.
add_subdirectory(cli)
if(BICAMERAL_WEB)
  add_subdirectory(web)
endif()
