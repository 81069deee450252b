# One static library per module; each globs its own folder so modules can grow
# without touching this file. Dependencies follow the table "Modules and who may
# know whom" in docs/architecture.md:
# core <- spatial <- {dem, sph, fvm} <- coupling <- run <- app; io is used by run;
# parallel (MPI ranks) sits on core and serves dem.
# A module's include path is its own folder only; a dependant gets it through
# the PUBLIC link below, so a module sees the headers of the modules it may
# know and no others (tests/module_walls.py checks every include against the
# table).
#
# Installed (cmake/laden_install.cmake), laden_<module> is laden::<module> and
# every public header lies in <includedir>/laden/, included as
# <laden/config.hpp>.
include(GNUInstallDirs)
function(laden_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(sources)
    add_library(laden_${name} STATIC ${sources})
    # Position-independent: the libraries link into the Python module
    # (python/, a shared object) as well as into the program.
    set_target_properties(laden_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  else()
    add_library(laden_${name} INTERFACE)
  endif()
  get_target_property(kind laden_${name} TYPE)
  set(include_dirs $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${name}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(kind STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(laden_${name} INTERFACE ${include_dirs})
    target_link_libraries(laden_${name} INTERFACE ${M_DEPS})
  else()
    target_include_directories(laden_${name} PUBLIC ${include_dirs})
    target_link_libraries(laden_${name} PUBLIC ${M_DEPS})
  endif()
  set_target_properties(laden_${name} PROPERTIES EXPORT_NAME ${name})
  add_library(laden::${name} ALIAS laden_${name})
  set_property(GLOBAL APPEND PROPERTY laden_modules ${name})
endfunction()

laden_module(core DEPS fmt::fmt OpenMP::OpenMP_CXX)
target_link_libraries(laden_core PRIVATE tomlplusplus::tomlplusplus)
laden_module(spatial DEPS laden_core)
laden_module(io DEPS laden_core nlohmann_json::nlohmann_json)
target_link_libraries(laden_io PRIVATE ZLIB::ZLIB)  # the binary_zlib VTK frames
laden_module(parallel DEPS laden_core MPI::MPI_CXX)
laden_module(dem DEPS laden_spatial laden_parallel)
laden_module(sph DEPS laden_spatial laden_parallel)
laden_module(fvm DEPS laden_spatial Eigen3::Eigen)
# hypre's structured solvers (hypre_struct_solver.cpp); hidden behind the
# LinearSolver interface, so no hypre or MPI header reaches a dependant.
target_link_libraries(laden_fvm PRIVATE HYPRE::HYPRE MPI::MPI_CXX)
laden_module(coupling DEPS laden_dem laden_sph laden_fvm)
laden_module(run DEPS laden_coupling laden_io)

add_executable(laden app/main.cpp)
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
list(REMOVE_ITEM app_sources ${CMAKE_CURRENT_SOURCE_DIR}/app/main.cpp)
target_sources(laden PRIVATE ${app_sources})
target_include_directories(laden PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/app)
target_link_libraries(laden PRIVATE laden_run CLI11::CLI11)

# The program finds its data (cases/, tools/) relative to itself
# (app/data_folder.hpp): the install layout's path from the program's folder
# to <datadir>/laden. The build tree lays out the same path from the
# program's folder (build/share/laden), linking the source's folders, so
# edits stay live.
file(RELATIVE_PATH data_from_program ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/laden)
target_compile_definitions(laden PRIVATE LADEN_VERSION="${PROJECT_VERSION}"
                                         LADEN_DATA_FROM_PROGRAM="${data_from_program}")
cmake_path(ABSOLUTE_PATH data_from_program BASE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} NORMALIZE
           OUTPUT_VARIABLE build_data)
cmake_path(IS_PREFIX CMAKE_BINARY_DIR ${build_data} NORMALIZE build_data_inside)
if(build_data_inside)
  file(MAKE_DIRECTORY ${build_data})
  foreach(folder cases tools)
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${build_data}/${folder} SYMBOLIC)
  endforeach()
else()
  message(WARNING "the data folder ${data_from_program} next to the build's program lies outside the build tree: "
                  "build/src/laden paper needs --campaign")
endif()

include(${PROJECT_SOURCE_DIR}/cmake/laden_install.cmake)
