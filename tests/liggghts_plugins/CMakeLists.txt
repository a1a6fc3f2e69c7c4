# Tests of liggghts_plugins: GoogleTest units (label unit) and case tests
# that run liggghts-bedflow on small inputs in a scratch folder under the
# build tree (label case; MPI ones also parallel).

# ------------------------------------------------------------------ units
add_executable(liggghts_plugins_unit_tests
  unit/voigt_law_test.cpp
)
target_link_libraries(liggghts_plugins_unit_tests PRIVATE bedflow_dem_kernels GTest::gtest_main)
gtest_discover_tests(liggghts_plugins_unit_tests
  TEST_PREFIX "liggghts_plugins.unit."
  PROPERTIES LABELS unit)

# ------------------------------------------------------------------ cases
# Checks use Debian's python3 (standard library only).
find_program(BEDFLOW_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT BEDFLOW_PYTHON3)
  find_program(BEDFLOW_PYTHON3 python3 REQUIRED)
endif()
set(LG_CASES ${CMAKE_CURRENT_SOURCE_DIR}/cases)
set(LG_SCRATCH ${CMAKE_CURRENT_BINARY_DIR}/scratch)

# bedflow_lg_case(<name> <script.py> [PARALLEL] ARGS ...)
function(bedflow_lg_case name script)
  cmake_parse_arguments(C "PARALLEL" "" "ARGS" ${ARGN})
  add_test(NAME liggghts_plugins.case.${name}
    COMMAND ${BEDFLOW_PYTHON3} ${LG_CASES}/${script}
            $<TARGET_FILE:liggghts-bedflow> ${LG_SCRATCH}/${name} ${C_ARGS})
  set(labels case)
  if(C_PARALLEL)
    list(APPEND labels parallel)
  endif()
  set_tests_properties(liggghts_plugins.case.${name} PROPERTIES
    LABELS "${labels}" TIMEOUT 300)
endfunction()

# Restitution and contact duration of single impacts vs the exact solution
# of the linear spring-dashpot (tolerance 1 % on e, 2 % on t_c): against a
# wall and against an equal sphere, with and without tension, for the study's
# restitutions.  200 steps per contact, 1000 for e = 0.1: LIGGGHTS' velocity
# Verlet feeds the dashpot a half-step-old velocity and releases the contact
# at a step boundary, an O(dt) error that grows with the damping (e = 0.1:
# -3.3 % at 200 steps, -0.2 % at 1000; see bench/liggghts/restitution_convergence.sh).
foreach(partner wall sphere)
  foreach(e 0.1 0.5 0.92 0.95 0.999)
    if(e STREQUAL "0.1")
      set(steps 1000)
    else()
      set(steps 200)
    endif()
    foreach(tension on off)
      bedflow_lg_case(voigt_impact_${partner}_e${e}_tension_${tension} check_impact.py
        ARGS --partner ${partner} --e ${e} --tension ${tension} --steps-per-contact ${steps})
    endforeach()
  endforeach()
endforeach()
