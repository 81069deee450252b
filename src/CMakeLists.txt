# One static library per module; each globs its own folder so modules can grow
# without touching this file. Dependencies follow the table "Modules and who may
# know whom" in docs/architecture.md:
# core <- spatial <- {dem, sph, fvm} <- coupling <- run <- app; io is used by run.
# A module's include path is its own folder only; a dependant gets it through
# the PUBLIC link below, so a module sees the headers of the modules it may
# know and no others (tests/module_walls.py checks every include against the
# table).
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
  if(kind STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(laden_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/${name})
    target_link_libraries(laden_${name} INTERFACE ${M_DEPS})
  else()
    target_include_directories(laden_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${name})
    target_link_libraries(laden_${name} PUBLIC ${M_DEPS})
  endif()
endfunction()

laden_module(core DEPS fmt::fmt OpenMP::OpenMP_CXX)
target_link_libraries(laden_core PRIVATE tomlplusplus::tomlplusplus)
laden_module(spatial DEPS laden_core)
laden_module(io DEPS laden_core nlohmann_json::nlohmann_json)
target_link_libraries(laden_io PRIVATE ZLIB::ZLIB)  # the binary_zlib VTK frames
laden_module(dem DEPS laden_spatial)
laden_module(sph DEPS laden_spatial)
laden_module(fvm DEPS laden_spatial Eigen3::Eigen)
laden_module(coupling DEPS laden_dem laden_sph laden_fvm)
laden_module(run DEPS laden_coupling laden_io)

add_executable(laden app/main.cpp)
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
list(REMOVE_ITEM app_sources ${CMAKE_CURRENT_SOURCE_DIR}/app/main.cpp)
target_sources(laden PRIVATE ${app_sources})
target_include_directories(laden PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/app)
target_link_libraries(laden PRIVATE laden_run CLI11::CLI11)
target_compile_definitions(laden PRIVATE LADEN_VERSION="${PROJECT_VERSION}" LADEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
