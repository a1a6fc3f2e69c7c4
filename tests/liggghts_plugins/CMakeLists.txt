# Tests of liggghts_plugins: GoogleTest units (label unit) and case tests
# that run liggghts-bedflow on small inputs in a scratch folder under the
# build tree (label case; MPI ones also parallel).

# ------------------------------------------------------------------ units
add_executable(liggghts_plugins_unit_tests
  unit/csv_file_test.cpp
  ${PROJECT_SOURCE_DIR}/liggghts_plugins/common/csv_file.cpp
  unit/rolling_resistance_law_test.cpp
  unit/sphere_slice_test.cpp
  unit/terminal_speed_test.cpp
  unit/time_step_advice_test.cpp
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

# bedflow_lg_case(<name> <script.py> [PARALLEL] [ASAN] [VALGRIND] ARGS ...)
# ASAN: also as liggghts_plugins.asan.<name>, run by the sanitized driver;
# VALGRIND: also as liggghts_plugins.valgrind.<name> (label long), run under
# valgrind's memcheck (demcase.py fails the test on any report of either)
function(bedflow_lg_case name script)
  cmake_parse_arguments(C "PARALLEL;ASAN;VALGRIND" "" "ARGS" ${ARGN})
  set(labels case)
  if(C_PARALLEL)
    list(APPEND labels parallel)
  endif()
  add_test(NAME liggghts_plugins.case.${name}
    COMMAND ${BEDFLOW_PYTHON3} ${LG_CASES}/${script}
            $<TARGET_FILE:liggghts-bedflow> ${LG_SCRATCH}/${name} ${C_ARGS})
  set_tests_properties(liggghts_plugins.case.${name} PROPERTIES
    LABELS "${labels}" TIMEOUT 300)
  if(C_ASAN)
    add_test(NAME liggghts_plugins.asan.${name}
      COMMAND ${BEDFLOW_PYTHON3} ${LG_CASES}/${script}
              $<TARGET_FILE:liggghts-bedflow-asan> ${LG_SCRATCH}/asan/${name} ${C_ARGS})
    # leaks: Open MPI's own allocations at exit are not bedflow's
    set_tests_properties(liggghts_plugins.asan.${name} PROPERTIES
      LABELS "${labels};asan" TIMEOUT 300
      ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  endif()
  if(C_VALGRIND)
    add_test(NAME liggghts_plugins.valgrind.${name}
      COMMAND ${BEDFLOW_PYTHON3} ${LG_CASES}/${script}
              ${CMAKE_CURRENT_SOURCE_DIR}/valgrind_liggghts.sh ${LG_SCRATCH}/valgrind/${name} ${C_ARGS})
    set_tests_properties(liggghts_plugins.valgrind.${name} PROPERTIES
      LABELS "${labels};long" TIMEOUT 1800
      ENVIRONMENT "BEDFLOW_VALGRIND_EXE=$<TARGET_FILE:liggghts-bedflow>")
  endif()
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

# Time-step advisor on the study's own chapter-2 setting (K 4000 N/m, dt 1e-5 s,
# 0.388 mm fines): refused, with the steps per contact in the message; warn
# mode runs and shows the warning; a resolved time step passes.
bedflow_lg_case(advisor_refuses_study_setting check_error.py ARGS --script study_fines.in
  --var K=4000 --var e=0.5 --var dt=1e-5 --var mode=error
  --expect "contact 1-2(frozen) lasts 1.041e-05 s" --expect "only 1.04 steps"
  --expect "at least 20 steps per contact" --expect "proposal: dt <= 3.68e-07 s")
bedflow_lg_case(advisor_warn_mode_runs check_error.py ARGS --script study_fines.in --must-run
  --var K=4000 --var e=0.5 --var dt=1e-5 --var mode=warn --expect "WARNING: fix bedflow/advisor")
bedflow_lg_case(advisor_accepts_resolved_step check_error.py ARGS --script study_fines.in --must-run
  --var K=4000 --var e=0.5 --var dt=3e-7 --var mode=error --expect "1-2(frozen)" --forbid "REFUSED")
bedflow_lg_case(advisor_refuses_stiff_spring check_error.py ARGS --script study_fines.in
  --var K=1e6 --var e=0.5 --var dt=1e-6 --var mode=error --expect "steps per contact are needed")

# Bad inputs: each must stop with a message naming the style, the keyword,
# the bad value and what is allowed.
set(bad_base --script bad_input.in --var K=4000 --var dt=1e-7)
function(bedflow_bad_input name line)
  bedflow_lg_case(bad_input_${name} check_error.py ASAN VALGRIND ARGS ${bad_base} --line "${line}" ${ARGN})
endfunction()
bedflow_lg_case(bad_input_voigt_negative_kn check_error.py ARGS --script bad_input.in
  --var K=-5 --var e=0.5 --var dt=1e-7 --line=
  --expect "model voigt: property 'kn' of type pair (1,1) is -5 N/m" --expect "allowed: kn > 0")
bedflow_lg_case(bad_input_voigt_zero_restitution check_error.py ARGS --script bad_input.in
  --var K=4000 --var e=0 --var dt=1e-7 --line=
  --expect "property 'coefficientRestitution' of type pair (1,1) is 0" --expect "allowed: 0 < coefficientRestitution <= 1")
bedflow_lg_case(bad_input_voigt_restitution_above_one check_error.py ARGS --script bad_input.in
  --var K=4000 --var e=1.2 --var dt=1e-7 --line=
  --expect "is 1.2" --expect "allowed: 0 < coefficientRestitution <= 1")
bedflow_bad_input(voigt_tension_value "pair_style gran model voigt tangential history tension maybe"
  --var e=0.5 --expect "pair_style gran model voigt" --expect "'tension'" --expect "'maybe'" --expect "tension on|off")
bedflow_bad_input(voigt_unknown_keyword "pair_style gran model voigt tangential history stiff yes"
  --var e=0.5 --expect "pair_style gran model voigt" --expect "'stiff'" --expect "Allowed settings")
bedflow_bad_input(voigt_unregistered_combination "pair_style gran model voigt tangential history rolling_friction cdt"
  --var e=0.5 --expect "'model voigt tangential history rolling_friction cdt' is not registered"
  --expect "Registered combinations are: 'model voigt tangential history'")
bedflow_bad_input(voigt_kt_missing "pair_style gran model voigt tangential history use_kt on\npair_coeff * *"
  --var e=0.5 --expect "kt" --expect "model voigt")
bedflow_bad_input(advisor_min_steps_zero "fix adv all bedflow/advisor min_steps 0"
  --var e=0.5 --expect "fix bedflow/advisor (id adv): keyword 'min_steps' has value '0'" --expect "allowed: an integer >= 1")
bedflow_bad_input(advisor_overlap_above_one "fix adv all bedflow/advisor max_overlap 1.5"
  --var e=0.5 --expect "keyword 'max_overlap' has value '1.5'" --expect "allowed: a number between 0 and 1")
bedflow_bad_input(advisor_mode_value "fix adv all bedflow/advisor mode maybe"
  --var e=0.5 --expect "keyword 'mode' has value 'maybe'" --expect "allowed: error|warn")
bedflow_bad_input(advisor_unknown_keyword "fix adv all bedflow/advisor speed 3"
  --var e=0.5 --expect "fix bedflow/advisor (id adv): unknown keyword 'speed'" --expect "allowed keywords: mode")
bedflow_bad_input(advisor_negative_speed "fix adv all bedflow/advisor impact_speed -1"
  --var e=0.5 --expect "keyword 'impact_speed' has value '-1'" --expect "allowed: a number > 0")
bedflow_bad_input(advisor_missing_value "fix adv all bedflow/advisor fall_height"
  --var e=0.5 --expect "keyword 'fall_height' needs a value (missing)")
bedflow_bad_input(advisor_expect_bad_type "fix adv all bedflow/advisor expect 7 0.001 1000"
  --var e=0.5 --expect "keyword 'expect (type)' has value '7'" --expect "allowed: an atom type 1..2")
bedflow_bad_input(frozen_unknown_keyword "fix bedfix bed bedflow/frozen exclude yes"
  --var e=0.5 --expect "fix bedflow/frozen (id bedfix): unknown keyword 'exclude'" --expect "allowed keywords: exclude_pairs, prune_list, mesh_walls")
bedflow_bad_input(frozen_bad_mesh_walls "fix bedfix bed bedflow/frozen mesh_walls drop"
  --var e=0.5 --expect "fix bedflow/frozen (id bedfix)" --expect "mesh_walls" --expect "'drop'" --expect "exclude|keep")
bedflow_bad_input(frozen_group_all "fix bedfix all bedflow/frozen"
  --var e=0.5 --expect "fix bedflow/frozen (id bedfix): group 'all' cannot be frozen")
bedflow_bad_input(frozen_but_integrated "fix bedfix bed bedflow/frozen\nfix nve2 all nve/sphere"
  --var e=0.5 --expect "fix nve/sphere (id nve2) integrates 1 frozen particles of group 'bed'")

# the same against a mesh wall (a triangulated floor)
foreach(e 0.5 0.92)
  foreach(tension on off)
    bedflow_lg_case(voigt_impact_mesh_e${e}_tension_${tension} check_impact.py
      ARGS --partner mesh --e ${e} --tension ${tension})
  endforeach()
endforeach()

# e = 1 conserves kinetic energy: (v_out/v_in)^2 within 0.1 %, i.e. e within 0.05 %
foreach(partner wall sphere)
  bedflow_lg_case(voigt_impact_${partner}_e1_energy check_impact.py
    ARGS --partner ${partner} --e 1.0 --tension on --tol-e 0.0005)
endforeach()

# voigt against LIGGGHTS' own hooke/stiffness (same K, damping from e):
# forces to round-off, 64-sphere trajectories within 1e-9 relative
bedflow_lg_case(voigt_matches_hooke_stiffness check_hooke.py)

# The study's restitution calibration under gravity (tutorial orifice/restitution)
bedflow_lg_case(drop_restitution_092 check_drop.py
  ARGS ${PROJECT_SOURCE_DIR}/tutorials/orifice/restitution)

# Measurements: known placements give the exact hold-up (total and void
# basis); sensor-plane times of free falls; injection at a count rate or a
# mass flow, continuous or in batches, within one particle of rate x time,
# with an exact mass balance and hold-up checked against the positions.
bedflow_lg_case(holdup_known_placements check_placements.py ASAN VALGRIND)
bedflow_lg_case(sensor_planes_free_fall check_sensors.py ASAN VALGRIND)
bedflow_lg_case(inject_count_continuous check_inject.py ARGS --kind count_rate --rate 3000)
bedflow_lg_case(inject_count_batches check_inject.py ASAN VALGRIND ARGS --kind count_rate --rate 3000 --every 0.02)
bedflow_lg_case(inject_mass_continuous check_inject.py ARGS --kind mass_rate --rate 5e-4)
bedflow_lg_case(inject_mass_batches check_inject.py ARGS --kind mass_rate --rate 5e-4 --every 0.025)

# 1 vs 2 MPI ranks: identical injection and trajectories; the same porosity of a pour
bedflow_lg_case(ranks_1v2_injection_trajectories check_ranks.py PARALLEL ARGS --case inject)
bedflow_lg_case(ranks_1v2_pour_porosity check_ranks.py PARALLEL ARGS --case pour)

# Bad inputs of the measurement and injection fixes
bedflow_bad_input(holdup_bands_reversed "fix h fines bedflow/holdup bands 2 0 0.02 0.01 every 10 file h.csv"
  --var e=0.5 --expect "fix bedflow/holdup (id h): keyword 'bands (edge 2)' has value '0.01'"
  --expect "band edges in increasing order")
bedflow_bad_input(holdup_void_without_bed "fix h fines bedflow/holdup bands 1 0 0.02 basis void every 10 file h.csv"
  --var e=0.5 --expect "basis void needs keyword 'bed'")
bedflow_bad_input(holdup_missing_every "fix h fines bedflow/holdup bands 1 0 0.02 file h.csv"
  --var e=0.5 --expect "keyword 'every' is required")
bedflow_bad_input(inject_no_seed "region r block 0 0.001 0 0.001 0.004 0.005 units box\nfix i fines bedflow/inject region r type 1 density 1369 count_rate 10 diameters 1 0.0004 1 velocity 0 0 -1"
  --var e=0.5 --expect "fix bedflow/inject (id i): keyword 'seed' is required")
bedflow_bad_input(inject_negative_rate "region r block 0 0.001 0 0.001 0.004 0.005 units box\nfix i fines bedflow/inject region r count_rate -10"
  --var e=0.5 --expect "keyword 'count_rate' has value '-10'" --expect "allowed: a number > 0")
bedflow_bad_input(inject_unknown_region "fix i fines bedflow/inject region nowhere"
  --var e=0.5 --expect "keyword 'region' has value 'nowhere'" --expect "allowed: the id of a defined region")
# a feed region outside the box: refused (the counters used to rise while
# nothing was created)
bedflow_bad_input(inject_region_outside_box "region r block 0 0.001 0 0.001 0.05 0.06 units box\nfix i fines bedflow/inject region r type 1 density 1369 seed 3 count_rate 1000 diameters 1 0.0004 1 velocity 0 0 -1"
  --var e=0.5 --expect "fix bedflow/inject (id i): the region 'r' (x 0..0.001, y 0..0.001, z 0.05..0.06) lies outside the simulation box")
bedflow_bad_input(inject_flux_without_area "region r block 0 0.001 0 0.001 0.004 0.005 units box\nfix i fines bedflow/inject region r type 1 density 1369 seed 3 mass_flux 0.06 diameters 1 0.0004 1 velocity 0 0 -1"
  --var e=0.5 --expect "mass_flux needs keyword 'area'")
# two outputs writing one file: refused (their rows used to interleave)
bedflow_bad_input(two_outputs_one_file "fix s1 fines bedflow/sensors upper 0.02 lower 0.01 file s.csv\nfix s2 fines bedflow/sensors upper 0.005 lower 0.001 file ./s.csv"
  --var e=0.5 --expect "fix bedflow/sensors (id s2): keyword 'file' has value './s.csv'" --expect "another output of this run already writes './s.csv'")
bedflow_bad_input(sensors_planes_reversed "fix s fines bedflow/sensors upper 0.01 lower 0.02 file s.csv"
  --var e=0.5 --expect "fix bedflow/sensors (id s): keyword 'lower' has value '0.02'"
  --expect "allowed: a height below the upper plane")
bedflow_bad_input(massbalance_outlet_side "fix m fines bedflow/massbalance every 10 file m.csv outlet sideways 0"
  --var e=0.5 --expect "keyword 'outlet' has value 'sideways'" --expect "allowed: above|below")

# Rolling resistance M_r = 3/8 alpha r_c |F_n|: deceleration of a rolling sphere
bedflow_lg_case(rolling_contact_circle_deceleration check_rolling.py ASAN VALGRIND)
bedflow_bad_input(rolling_negative_alpha "fix rf all property/global coefficientRollingFriction peratomtypepair 2 -0.1 0.7 0.7 0.7\npair_style gran model voigt tangential history rolling_friction contact_circle\npair_coeff * *"
  --var e=0.5 --expect "rolling_friction contact_circle: property 'coefficientRollingFriction' of type pair (1,1) is -0.1"
  --expect "allowed: alpha >= 0")

# DEM-only orifice tutorial (smoke mode): drops from A-F with ensembles, 30-fine arch case
bedflow_lg_case(tutorial_orifice_dem_smoke check_tutorial_orifice_dem.py
  ARGS ${PROJECT_SOURCE_DIR}/tutorials/orifice/dem)

# Contact force on a group and contact count (a fine resting on a frozen
# sphere presses with its weight), and the local hold-up VTK grid
bedflow_lg_case(contact_force_and_holdup_grid check_resting.py)
bedflow_bad_input(contactforce_after_gravity "fix g all gravity 9.81 vector 0 0 -1\nfix cf bed bedflow/contactforce every 1 file cf.csv"
  --var e=0.5 --expect "fix bedflow/contactforce (id cf): fix gravity (id g) acts on forces before it")
bedflow_bad_input(holdupgrid_reversed_bounds "fix hg fines bedflow/holdupgrid grid 2 2 2 every 10 folder vtk bounds 0 1 0 1 1 0"
  --var e=0.5 --expect "fix bedflow/holdupgrid (id hg): keyword 'bounds' has value '0'"
  --expect "allowed: upper bound above the lower one")

# The driver's command line (-in -log -echo -var, -screen none)
bedflow_lg_case(driver_command_line check_cli.py)
# SIGINT part-way through a run: exit code 130, not 0
bedflow_lg_case(driver_interrupt_exit_code check_interrupt.py)
# Advisor default impact speed from the gas: the 0.388 mm fine's terminal speed
# (Schiller-Naumann, 1.94 m/s in the spec; frozen bed beads are not counted)
bedflow_bad_input(advisor_gas_terminal_speed "fix bedfix bed bedflow/frozen\nfix adv all bedflow/advisor gas 1.2 1.8e-5 expect 1 0.000388 1369"
  --var e=0.5 --must-run --expect "impact speed 1.942 m/s")
bedflow_bad_input(advisor_gas_missing_viscosity "fix adv all bedflow/advisor gas 1.2"
  --var e=0.5 --expect "keyword 'gas (viscosity)' needs a value (missing)")

# The static bed (beads outside the atoms) moves a fine dropped through it
# as the frozen-atom bed does: within 1e-9 m over five contacts, also with
# rolling resistance and on 2 ranks
bedflow_lg_case(static_bed_same_trajectory check_static_bed.py PARALLEL ASAN)
# Frozen-frozen pairs stay out of the neighbour lists (and in with exclude_pairs no)
bedflow_lg_case(frozen_pairs_excluded check_frozen_pairs.py ASAN VALGRIND)
# ... and frozen atoms out of the mesh walls' neighbour lists
bedflow_lg_case(frozen_wall_excluded check_frozen_wall.py)
# ... and the bed beads that touch no mobile particle out of the pair's list,
# without changing a bit of the motion (1 and 2 ranks)
bedflow_lg_case(frozen_list_pruned check_frozen_prune.py PARALLEL)
bedflow_lg_case(inject_mass_flux_area check_inject.py ARGS --kind mass_flux --rate 5 --area 1e-4)

# The advisor counts the shorter no-tension contact: at dt 4.8e-7 s the
# fine-bed contact has 21.7 steps with tension, 18.7 without (refused)
bedflow_bad_input(advisor_counts_no_tension_contact "fix bedfix bed bedflow/frozen\npair_style gran model voigt tangential history tension off\npair_coeff * *\nfix adv all bedflow/advisor impact_speed 1"
  --var e=0.5 --var dt=4.8e-7 --expect "tension off), only 18.7 steps")
bedflow_bad_input(advisor_passes_tension_contact "fix bedfix bed bedflow/frozen\nfix adv all bedflow/advisor impact_speed 1"
  --var e=0.5 --var dt=4.8e-7 --must-run --expect "21.7" --forbid "REFUSED")
bedflow_lg_case(sensor_planes_free_fall_2ranks check_sensors.py PARALLEL ARGS 2)

# A LIGGGHTS run restarted on its own (read_restart) continues the clock,
# the injection and every output: sensor, contact-force and hold-up tables
# byte-identical to the uninterrupted run's (1 and 2 ranks)
bedflow_lg_case(outputs_continue_after_read_restart check_outputs_resume.py ASAN VALGRIND)
bedflow_lg_case(outputs_continue_after_read_restart_2ranks check_outputs_resume.py PARALLEL ARGS 2)

# A rank-local LIGGGHTS error (Error::one, then MPI_Abort) reaches a piped
# screen: stdio is flushed before the abort (without it the message was lost)
bedflow_bad_input(error_one_reaches_pipe "fix p all print 1 'x' file nodir/f.txt"
  --var e=0.5 --expect "ERROR on proc 0: Cannot open fix print file nodir/f.txt")
# bedflow/staticbed: its keywords, its bed file (each line checked, named
# with its line number) and its contact model against the pair's
set(sb_head "print '2 atoms' file b.data\nprint 'Atoms' append b.data")
bedflow_bad_input(staticbed_unknown_keyword "fix sb fines bedflow/staticbed file b.data colour red model voigt tangential history"
  --var e=0.5 --expect "fix bedflow/staticbed (id sb): unknown keyword 'colour'" --expect "file, max_contacts, model")
bedflow_bad_input(staticbed_no_model "fix sb fines bedflow/staticbed file b.data"
  --var e=0.5 --expect "fix bedflow/staticbed (id sb): keyword 'model' is required")
bedflow_bad_input(staticbed_missing_file "fix sb fines bedflow/staticbed file nope.data model voigt tangential history"
  --var e=0.5 --expect "bed file 'nope.data': cannot open file 'nope.data'")
bedflow_bad_input(staticbed_bad_type "${sb_head}\nprint '1 1 0.002 7850 0 0 0.005' append b.data\nprint '2 7 0.002 7850 0 0 0.008' append b.data\nfix sb fines bedflow/staticbed file b.data model voigt tangential history"
  --var e=0.5 --expect "bed file 'b.data': line 4: type 7 is not an atom type 1..2")
bedflow_bad_input(staticbed_outside_box "${sb_head}\nprint '1 1 0.002 7850 0 0 0.005' append b.data\nprint '2 1 0.002 7850 0 0.02 0.008' append b.data\nfix sb fines bedflow/staticbed file b.data model voigt tangential history"
  --var e=0.5 --expect "line 4: bead 2 at 0 0.02 0.008 lies outside the simulation box (y -0.01 to 0.01)")
bedflow_bad_input(staticbed_short_file "${sb_head}\nprint '1 1 0.002 7850 0 0 0.005' append b.data\nfix sb fines bedflow/staticbed file b.data model voigt tangential history"
  --var e=0.5 --expect "the header declares 2 atoms, the Atoms section holds 1")
bedflow_bad_input(staticbed_other_model "${sb_head}\nprint '1 1 0.002 7850 0 0 0.005' append b.data\nprint '2 1 0.002 7850 0 0 0.008' append b.data\nfix sb fines bedflow/staticbed file b.data model voigt tangential no_history"
  --var e=0.5 --expect "fix bedflow/staticbed (id sb): its contact model differs from the pair style's")
# Every registered combination and setting runs (smoke: the fine falls onto the frozen sphere)
bedflow_bad_input(runs_voigt_no_history "fix bedfix bed bedflow/frozen\nfix g all gravity 9.81 vector 0 0 -1\npair_style gran model voigt tangential no_history\npair_coeff * *"
  --var e=0.5 --must-run --expect "Loop time")
bedflow_bad_input(runs_voigt_settings "fix bedfix bed bedflow/frozen\nfix g all gravity 9.81 vector 0 0 -1\nfix kt all property/global kt peratomtypepair 2 2000 2000 2000 2000\npair_style gran model voigt tangential history tension off use_kt on tangential_damping off\npair_coeff * *"
  --var e=0.5 --must-run --expect "Loop time")
bedflow_lg_case(ranks_1v2_drop_on_frozen_sphere check_ranks.py PARALLEL
  ARGS --case drop --tutorial ${PROJECT_SOURCE_DIR}/tutorials/orifice/restitution)

bedflow_finish_tests()
