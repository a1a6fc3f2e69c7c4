# bedflow's LIGGGHTS side: contact laws, fixes and computes registered at run
# time into Debian's LIGGGHTS 3.8 (libliggghts), and the liggghts-bedflow
# driver.  See docs/liggghts-plugins.md.

# ---------------------------------------------------------------- LIGGGHTS
set(LIGGGHTS_SYSTEM_INCLUDE_DIR "/usr/include/liggghts" CACHE PATH
    "Headers of the installed LIGGGHTS (Debian: libliggghts-dev)")
find_library(LIGGGHTS_LIBRARY NAMES liggghts
  DOC "The installed LIGGGHTS shared library (Debian: libliggghts3)")
if(NOT LIGGGHTS_LIBRARY OR NOT EXISTS "${LIGGGHTS_SYSTEM_INCLUDE_DIR}/lammps.h")
  message(FATAL_ERROR "LIGGGHTS library or headers not found "
    "(library: '${LIGGGHTS_LIBRARY}', headers: '${LIGGGHTS_SYSTEM_INCLUDE_DIR}'). "
    "Install them with: apt-get install liggghts libliggghts-dev")
endif()

# The include overlay (generated headers + repaired stand-in), built now, at
# configure time, under the build tree; never committed.
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/LiggghtsOverlay.cmake)
set(LIGGGHTS_OVERLAY_DIR "${CMAKE_CURRENT_BINARY_DIR}/liggghts-include-overlay")
bedflow_make_liggghts_overlay("${LIGGGHTS_SYSTEM_INCLUDE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/overlay" "${LIGGGHTS_OVERLAY_DIR}")
# Rebuild the overlay when the installed headers or our repairs change.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  "${LIGGGHTS_SYSTEM_INCLUDE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/overlay")

add_library(bedflow::liggghts_headers INTERFACE IMPORTED GLOBAL)
# Only the overlay, never /usr/include/liggghts itself (see the overlay notes).
# SYSTEM: LIGGGHTS' own headers are not held to our warning flags.
set_target_properties(bedflow::liggghts_headers PROPERTIES
  INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${LIGGGHTS_OVERLAY_DIR}"
  INTERFACE_INCLUDE_DIRECTORIES "${LIGGGHTS_OVERLAY_DIR}")
# GCC canonicalises system-header paths by default, which would resolve the
# overlay's symlinks back to /usr/include/liggghts and bypass the repaired
# header: keep the overlay's own paths.
target_compile_options(bedflow::liggghts_headers INTERFACE
  $<$<CXX_COMPILER_ID:GNU>:-fno-canonical-system-headers>)
target_link_libraries(bedflow::liggghts_headers INTERFACE "${LIGGGHTS_LIBRARY}" MPI::MPI_CXX)

# ---------------------------------------------------- pure kernels (header-only)
# The force laws and advisor maths, free of LIGGGHTS, testable alone.
add_library(bedflow_dem_kernels INTERFACE)
target_include_directories(bedflow_dem_kernels INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# ------------------------------------------------------------- plugin library
set(BEDFLOW_LIGGGHTS_SOURCES
  advisor/contact_law_listener.cpp
  common/argument_reader.cpp
  common/csv_file.cpp
  common/error_messages.cpp
  common/flush_on_abort.cpp
  contact/normal_model_voigt.cpp
  contact/rolling_model_contact_circle.cpp
  contact/static_partner_contact.cpp
  fixes/fix_advisor.cpp
  fixes/fix_contact_force.cpp
  fixes/fix_frozen.cpp
  fixes/fix_holdup_grid.cpp
  fixes/fix_holdup.cpp
  fixes/fix_inject.cpp
  fixes/fix_mass_balance.cpp
  fixes/fix_sensor_planes.cpp
  fixes/fix_static_bed.cpp
  registration/liggghts_private_access.cpp
  registration/style_table.cpp
)
add_library(bedflow_liggghts SHARED ${BEDFLOW_LIGGGHTS_SOURCES})
target_include_directories(bedflow_liggghts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bedflow_liggghts PUBLIC bedflow::liggghts_headers bedflow_dem_kernels)

# ------------------------------------------------------------------- driver
add_executable(liggghts-bedflow driver/liggghts_bedflow.cpp)
target_link_libraries(liggghts-bedflow PRIVATE bedflow_liggghts)

# A sanitized copy of the plugins and the driver (AddressSanitizer and
# UBSan), built from the same sources, for the bad-input tests and a few
# cases (no invalid read or write, no undefined behaviour). Debian's
# libliggghts is not instrumented: only bedflow's own code is checked.
# Unoptimised, to keep its compile time down, as the material CLI's.
if(BEDFLOW_BUILD_TESTS)
  set(sanitize -fsanitize=address,undefined -fno-omit-frame-pointer)
  add_library(bedflow_liggghts_asan SHARED ${BEDFLOW_LIGGGHTS_SOURCES})
  target_include_directories(bedflow_liggghts_asan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(bedflow_liggghts_asan PUBLIC bedflow::liggghts_headers bedflow_dem_kernels)
  target_compile_options(bedflow_liggghts_asan PRIVATE ${sanitize} -O0 -g)
  target_link_options(bedflow_liggghts_asan PUBLIC -fsanitize=address,undefined)
  add_executable(liggghts-bedflow-asan driver/liggghts_bedflow.cpp)
  target_compile_options(liggghts-bedflow-asan PRIVATE ${sanitize} -O0 -g)
  target_link_libraries(liggghts-bedflow-asan PRIVATE bedflow_liggghts_asan)
endif()
