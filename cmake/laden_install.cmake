# cmake --install (docs/architecture.md, "Install and the data folder"), in
# the GNUInstallDirs layout under the prefix:
#   bin/laden                         the program
#   lib/libladen_<module>.a           one static library per module
#   include/laden/*.hpp               their public headers (#include <laden/config.hpp>)
#   lib/cmake/laden/                  the CMake package: find_package(laden) gives
#                                     laden::<module> and laden::laden (everything)
#   share/laden/cases, share/laden/tools   the cases with the campaigns, the report tools
# Included from src/CMakeLists.txt, after the modules and the program.
include(CMakePackageConfigHelpers)

get_property(modules GLOBAL PROPERTY laden_modules)
set(module_targets "")
foreach(module ${modules})
  list(APPEND module_targets laden_${module})
  file(GLOB headers ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.hpp)
  install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/laden)
endforeach()

# The lane headers pick their builds by LADEN_GENERIC_LANES
# (vector_units.hpp): a program compiling them must see what the libraries saw.
if(LADEN_GENERIC_LANES)
  target_compile_definitions(laden_core INTERFACE LADEN_GENERIC_LANES)
endif()
# Sanitised libraries need the sanitizer runtimes in the program that links them.
if(LADEN_SANITIZE OR LADEN_FUZZ)
  target_link_options(laden_core INTERFACE -fsanitize=address,undefined)
endif()

# laden::laden: every module (run links all of them).
add_library(laden_everything INTERFACE)
target_link_libraries(laden_everything INTERFACE laden_run)
set_target_properties(laden_everything PROPERTIES EXPORT_NAME laden)
add_library(laden::laden ALIAS laden_everything)

install(TARGETS laden RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${module_targets} laden_everything EXPORT laden-targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

set(package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/laden)
set(LADEN_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/laden)
install(EXPORT laden-targets NAMESPACE laden:: DESTINATION ${package_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ladenConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/ladenConfig.cmake
                              INSTALL_DESTINATION ${package_dir}
                              PATH_VARS CMAKE_INSTALL_BINDIR LADEN_INSTALL_DATADIR)
# 0.x: a minor version may change the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ladenConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ladenConfig.cmake ${PROJECT_BINARY_DIR}/ladenConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/FindHYPRE.cmake
        DESTINATION ${package_dir})

install(DIRECTORY ${PROJECT_SOURCE_DIR}/cases ${PROJECT_SOURCE_DIR}/tools DESTINATION ${LADEN_INSTALL_DATADIR}
        PATTERN "__pycache__" EXCLUDE PATTERN "*.pyc" EXCLUDE)
