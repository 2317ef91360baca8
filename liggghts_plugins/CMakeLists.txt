# agglo LIGGGHTS plugin: shared library with the project's contact models,
# fixes and computes, built against the system LIGGGHTS 3.8 (Debian
# libliggghts-dev; no LIGGGHTS rebuild), and the drop-in launcher
# liggghts-agglo.  See docs/architecture.md.
cmake_minimum_required(VERSION 3.18)
project(agglo_liggghts VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 14)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(MPI REQUIRED COMPONENTS CXX)

find_path(LIGGGHTS_INCLUDE_DIR NAMES lammps.h pair_gran.h PATH_SUFFIXES liggghts
          PATHS /usr/include /usr/local/include)
find_library(LIGGGHTS_LIBRARY NAMES liggghts)
if(NOT LIGGGHTS_INCLUDE_DIR OR NOT EXISTS "${LIGGGHTS_INCLUDE_DIR}/contact_models.h")
  message(FATAL_ERROR "LIGGGHTS headers not found (need Debian package libliggghts-dev: "
                      "apt-get install libliggghts-dev); set LIGGGHTS_INCLUDE_DIR")
endif()
if(NOT LIGGGHTS_LIBRARY)
  message(FATAL_ERROR "libliggghts.so not found (apt-get install libliggghts-dev); set LIGGGHTS_LIBRARY")
endif()
message(STATUS "LIGGGHTS headers: ${LIGGGHTS_INCLUDE_DIR}")
message(STATUS "LIGGGHTS library: ${LIGGGHTS_LIBRARY}")

# --- generated style_*.h headers (Debian ships none) ---------------------
set(AGGLO_GEN_DIR "${CMAKE_CURRENT_BINARY_DIR}/generated")
file(GLOB AGGLO_LIGGGHTS_HEADERS "${LIGGGHTS_INCLUDE_DIR}/*.h")
add_custom_command(
  OUTPUT "${AGGLO_GEN_DIR}/.stamp"
  COMMAND ${CMAKE_COMMAND} -DLIGGGHTS_INCLUDE_DIR=${LIGGGHTS_INCLUDE_DIR} -DOUT_DIR=${AGGLO_GEN_DIR}
          -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/generate_styles.cmake"
  DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cmake/generate_styles.cmake" ${AGGLO_LIGGGHTS_HEADERS}
  COMMENT "Regenerating LIGGGHTS style_*.h headers from ${LIGGGHTS_INCLUDE_DIR}"
  VERBATIM)
add_custom_target(agglo_styles DEPENDS "${AGGLO_GEN_DIR}/.stamp")

# common settings for everything that includes LIGGGHTS headers
add_library(agglo_liggghts_headers INTERFACE)
target_include_directories(agglo_liggghts_headers INTERFACE
  "${CMAKE_CURRENT_SOURCE_DIR}/src" "${CMAKE_CURRENT_SOURCE_DIR}/src/upstream" "${AGGLO_GEN_DIR}" "${LIGGGHTS_INCLUDE_DIR}")
target_link_libraries(agglo_liggghts_headers INTERFACE MPI::MPI_CXX ${LIGGGHTS_LIBRARY})
# stock headers are old-style C++: keep their warnings out of ours
target_compile_options(agglo_liggghts_headers INTERFACE -Wno-deprecated-declarations)

# --- the plugin library ----------------------------------------------------
add_library(agglo_liggghts SHARED
  src/upstream/agglo_access.cpp
  src/upstream/agglo_interpose.cpp
  src/upstream/agglo_restart_interpose.cpp
  src/upstream/agglo_restart_settings.cpp
  src/agglo_register.cpp
  src/compute_bridges_atom.cpp
  src/compute_contact_forces.cpp
  src/upstream/agglo_tally.cpp
  src/upstream/agglo_tally_interpose.cpp
  src/upstream/agglo_triclinic_lamda.cpp
  src/fix_stokes_flow.cpp
  src/fix_bond_bpm.cpp
  src/fix_restart_forces.cpp
  src/fix_neighbor_affine.cpp
  src/fix_check_timestep_agglo.cpp)
add_dependencies(agglo_liggghts agglo_styles)
target_link_libraries(agglo_liggghts PUBLIC agglo_liggghts_headers PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(agglo_liggghts PRIVATE AGGLO_VERSION="${PROJECT_VERSION}")
# hidden visibility: the hundreds of inline LIGGGHTS symbols instantiated here
# must not override the library's own; only AGGLO_API symbols are exported
set_target_properties(agglo_liggghts PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  OUTPUT_NAME agglo_liggghts
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")

# --- the launcher ------------------------------------------------------------
add_executable(liggghts-agglo launcher/main.cpp)
# the plugin comes before libliggghts so that its Modify constructor hook
# takes precedence in symbol lookup
target_link_libraries(liggghts-agglo PRIVATE agglo_liggghts agglo_liggghts_headers)
target_link_options(liggghts-agglo PRIVATE -Wl,--no-as-needed)
set_target_properties(liggghts-agglo PROPERTIES
  BUILD_RPATH "${CMAKE_BINARY_DIR}" INSTALL_RPATH "$ORIGIN/../lib"
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")

# --- checks ------------------------------------------------------------------
# style headers vs. what libliggghts.so was built with (no plugin linked)
add_executable(agglo_style_check tests/style_check.cpp src/upstream/agglo_access.cpp)
add_dependencies(agglo_style_check agglo_styles)
target_link_libraries(agglo_style_check PRIVATE agglo_liggghts_headers)
set_target_properties(agglo_style_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")

include(GNUInstallDirs)
install(TARGETS agglo_liggghts liggghts-agglo)

enable_testing()
add_test(NAME style_headers_match_library COMMAND agglo_style_check)
