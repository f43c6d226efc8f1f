# Finds GMT's C API (Debian libgmt-dev: /usr/include/gmt/gmt.h, libgmt.so). GMT ships no
# pkg-config file or CMake package, only gmt-config. Sets GMT_FOUND and GMT_VERSION, and the
# imported target GMT::GMT.
find_path(GMT_INCLUDE_DIR gmt.h PATH_SUFFIXES gmt)
find_library(GMT_LIBRARY NAMES gmt)
find_program(GMT_CONFIG gmt-config)
if(GMT_CONFIG)
  execute_process(COMMAND ${GMT_CONFIG} --version OUTPUT_VARIABLE GMT_VERSION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(GMT REQUIRED_VARS GMT_LIBRARY GMT_INCLUDE_DIR VERSION_VAR GMT_VERSION)
if(GMT_FOUND AND NOT TARGET GMT::GMT)
  # Sources include <gmt/gmt.h>: the folder above gmt/, so that GMT's config.h and friends
  # never shadow another library's headers of the same name.
  get_filename_component(GMT_INCLUDE_PARENT "${GMT_INCLUDE_DIR}" DIRECTORY)
  add_library(GMT::GMT UNKNOWN IMPORTED)
  set_target_properties(GMT::GMT PROPERTIES IMPORTED_LOCATION "${GMT_LIBRARY}" INTERFACE_INCLUDE_DIRECTORIES "${GMT_INCLUDE_PARENT}")
endif()
mark_as_advanced(GMT_INCLUDE_DIR GMT_LIBRARY GMT_CONFIG)
