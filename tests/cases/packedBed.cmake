# Packed-bed tutorials, included from tests/cases/CMakeLists.txt.
# Every case in smoke mode: pour of a thin bed, a few coupled CFD steps;
# checks the fines' exact mass balance, the CSV headers, the plots, the
# holdUp fields and the injection count (tests/cases/packedbed.sh). From
# 30 s (model B) to a few minutes (case 1: model A's 2.6 mm alumina).
if(NOT DEFINED CASE_WORK)
    set(CASE_WORK "${PROJECT_BINARY_DIR}/case-tests")
endif()
foreach(c case1 case2 case3 case4 case5)
    add_test(NAME case.packedBed.${c}.smoke
             COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/packedbed.sh ${c} ${CASE_WORK}/packedBed/${c}-smoke)
    set_tests_properties(case.packedBed.${c}.smoke PROPERTIES LABELS "case" TIMEOUT 900
                         FIXTURES_SETUP packedBed_${c}_smoke)
endforeach()
# A smoke run is mostly its pour: the runs of one bed take the bed that one
# of them poured (BEDFLOW_REUSE_BED; its stamp still decides, so a bed
# poured from other inputs is poured again). Cases 4 and 5 have case 2's bed
# (the same beads, walls and pour: only the gas differs).
function(bedflow_reuse_bed test from)
    set_tests_properties(${test} PROPERTIES
        ENVIRONMENT "BEDFLOW_REUSE_BED=${CASE_WORK}/packedBed/${from}"
        FIXTURES_REQUIRED packedBed_${from})
endfunction()
set_tests_properties(case.packedBed.case2.smoke PROPERTIES FIXTURES_SETUP "packedBed_case2_smoke;packedBed_case2-smoke")
set_tests_properties(case.packedBed.case3.smoke PROPERTIES FIXTURES_SETUP "packedBed_case3_smoke;packedBed_case3-smoke")
bedflow_reuse_bed(case.packedBed.case4.smoke case2-smoke)
bedflow_reuse_bed(case.packedBed.case5.smoke case2-smoke)

# Case 2's smoke on the stair-stepped mesh (BEDFLOW_MESH=stepped: voidFraction
# divided, pressureGradient faceFlux, from constant/meshCoupling; the cases
# run on the O-grid by default): that path runs and passes the same checks
add_test(NAME case.packedBed.case2.steppedSmoke
         COMMAND ${CMAKE_COMMAND} -E env BEDFLOW_MESH=stepped
                 bash ${CMAKE_CURRENT_LIST_DIR}/packedbed.sh case2 ${CASE_WORK}/packedBed/case2-stepped-smoke)
set_tests_properties(case.packedBed.case2.steppedSmoke PROPERTIES LABELS "case" TIMEOUT 900
                     FIXTURES_SETUP packedBed_case2-stepped-smoke)

# Case 2's smoke with the static bed (BEDFLOW_BED=static): the fines end where
# they end with the frozen-atom bed, and the counts are the same
add_test(NAME case.packedBed.case2.staticBedSmoke
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/staticbed_smoke.sh ${CASE_WORK}/packedBed/case2-smoke
                 ${CASE_WORK}/packedBed/case2-static-smoke)
set_tests_properties(case.packedBed.case2.staticBedSmoke PROPERTIES LABELS "case" TIMEOUT 900
                     FIXTURES_REQUIRED packedBed_case2_smoke)

# Case 2's smoke with the gas on its own step (BEDFLOW_GAS_STEP=courant:
# adjustTimeStep, whole DEM steps from the Courant number) and the static bed:
# that path runs and passes the same checks
add_test(NAME case.packedBed.case2.gasStepSmoke
         COMMAND ${CMAKE_COMMAND} -E env BEDFLOW_GAS_STEP=courant BEDFLOW_BED=static
                 bash ${CMAKE_CURRENT_LIST_DIR}/packedbed.sh case2 ${CASE_WORK}/packedBed/case2-gas-step-smoke)
set_tests_properties(case.packedBed.case2.gasStepSmoke PROPERTIES LABELS "case" TIMEOUT 900)
bedflow_reuse_bed(case.packedBed.case2.gasStepSmoke case2-smoke)

# Case 3's smoke with the fines' rotation off (BEDFLOW_ROTATION=off: fix nve,
# as the study's decks; on, nve/sphere, is the default): that path runs and
# passes the same checks; a value other than on|off is refused by name
add_test(NAME case.packedBed.case3.rotationOffSmoke
         COMMAND ${CMAKE_COMMAND} -E env BEDFLOW_ROTATION=off
                 bash ${CMAKE_CURRENT_LIST_DIR}/packedbed.sh case3 ${CASE_WORK}/packedBed/case3-rotation-off-smoke)
set_tests_properties(case.packedBed.case3.rotationOffSmoke PROPERTIES LABELS "case" TIMEOUT 900)
bedflow_reuse_bed(case.packedBed.case3.rotationOffSmoke case3-smoke)
add_test(NAME case.packedBed.badRotation
         COMMAND bash -c "rm -rf \"$1\" && mkdir -p \"$1\" && cp -r \"$2\" \"$1/\" && cd \"$1/case3\" && \
                 if BEDFLOW_ROTATION=sideways ./Allrun --smoke > out 2>&1; then echo 'FAIL: accepted'; cat out; exit 1; fi; \
                 cat out; grep -q \"BEDFLOW_ROTATION 'sideways' is not allowed: 'on'\" out && grep -q \"'off'\" out \
                 && ! grep -q Traceback out"
                 bash ${CASE_WORK}/packedBed/badRotation ${CMAKE_CURRENT_LIST_DIR}/../../tutorials/packedBed/case3)
set_tests_properties(case.packedBed.badRotation PROPERTIES LABELS "case" TIMEOUT 120)

# The pour in layers (the full column's path: each settled layer frozen, the
# beads below its free band stored off the DEM and read back; no quick or
# smoke case takes it): a short bed in two layers on 2 ranks against one layer
# (tests/cases/layeredpour.sh), about 100 s
add_test(NAME case.packedBed.layeredPour
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/layeredpour.sh ${CASE_WORK}/packedBed/layeredPour)
set_tests_properties(case.packedBed.layeredPour PROPERTIES LABELS "case;parallel" TIMEOUT 900)

# The wall pressure probes lie in the wall's cell layer, for every mode and
# both meshes, models A and B (tests/cases/wallprobes.sh: blockMesh only,
# about 20 s)
add_test(NAME case.packedBed.wallProbes
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/wallprobes.sh ${CASE_WORK}/packedBed/wallProbes)
set_tests_properties(case.packedBed.wallProbes PROPERTIES LABELS "case" TIMEOUT 300)

# A run stopped at a written time and resumed (./Allrun --resume) reproduces
# the uninterrupted run (tests/cases/packedbed_restart.sh): on the O-grid on 1
# and 2 ranks, on the stepped mesh on 1
add_test(NAME case.packedBed.restart.stepped
         COMMAND ${CMAKE_COMMAND} -E env BEDFLOW_MESH=stepped
                 bash ${CMAKE_CURRENT_LIST_DIR}/packedbed_restart.sh ${CASE_WORK}/packedBed/restart-stepped)
set_tests_properties(case.packedBed.restart.stepped PROPERTIES LABELS "case" TIMEOUT 900)
bedflow_reuse_bed(case.packedBed.restart.stepped case2-stepped-smoke)
add_test(NAME case.packedBed.restart
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/packedbed_restart.sh ${CASE_WORK}/packedBed/restart)
set_tests_properties(case.packedBed.restart PROPERTIES LABELS "case" TIMEOUT 900)
bedflow_reuse_bed(case.packedBed.restart case2-smoke)
add_test(NAME case.packedBed.restart.np2
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/packedbed_restart.sh ${CASE_WORK}/packedBed/restart-np2 -np 2)
set_tests_properties(case.packedBed.restart.np2 PROPERTIES LABELS "case;parallel" TIMEOUT 900)
# the same with the static bed and the gas on its own step, on 2 ranks
add_test(NAME case.packedBed.restart.staticBedGasStep.np2
         COMMAND ${CMAKE_COMMAND} -E env BEDFLOW_BED=static BEDFLOW_GAS_STEP=courant
                 bash ${CMAKE_CURRENT_LIST_DIR}/packedbed_restart.sh ${CASE_WORK}/packedBed/restart-fast-np2 -np 2)
set_tests_properties(case.packedBed.restart.staticBedGasStep.np2 PROPERTIES LABELS "case;parallel" TIMEOUT 900)
bedflow_reuse_bed(case.packedBed.restart.staticBedGasStep.np2 case2-smoke)

# SIGINT at three moments (possibly while a time is written) and --resume:
# rows before each resume point byte for byte, later rows within 1e-8
add_test(NAME case.packedBed.restart.interrupted
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/packedbed_interrupt.sh ${CASE_WORK}/packedBed/interrupted)
set_tests_properties(case.packedBed.restart.interrupted PROPERTIES LABELS "case" TIMEOUT 900 COST 60)

# ParaView (pvpython under Xvfb) on the finished case-2 smoke run: reads
# holdUp, checks its integral against fines.csv and its per-area integrals
# and holdUp.csv against the particles' VTK dump, saves a PNG
# (tests/paraview/check_holdup.py); skipped (77) when
# ParaView is not installed (./Alltest --no-paraview)
add_test(NAME case.paraview.packedBed
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/../paraview/paraview.sh
                 ${CASE_WORK}/packedBed/case2-smoke ${CASE_WORK}/packedBed/case2-smoke/paraview.png)
set_tests_properties(case.paraview.packedBed PROPERTIES LABELS "case;paraview" TIMEOUT 300
                     SKIP_RETURN_CODE 77 FIXTURES_REQUIRED packedBed_case2_smoke)

# A coupled DEM group holding the frozen bed, which the gas has as fixedBed
# too, is refused at start-up (the bed counted twice)
add_test(NAME case.packedBed.badInput.bedCoupledTwice
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/bed_coupled_twice.sh
                 ${CASE_WORK}/packedBed/case2-smoke ${CASE_WORK}/packedBed/bedCoupledTwice)
set_tests_properties(case.packedBed.badInput.bedCoupledTwice PROPERTIES LABELS "case" TIMEOUT 300
                     FIXTURES_REQUIRED packedBed_case2_smoke)

# The blockage detector on simulations of one scene at d_p/D_p = 0.2 (must
# block) and 0.06 (must pass): tutorials/packedBed/blockage checks both
# verdicts itself. About 2 minutes.
add_test(NAME case.packedBed.blockageDetector
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/tutorial.sh
                 tutorials/packedBed/blockage ${CASE_WORK}/packedBed/blockage)
set_tests_properties(case.packedBed.blockageDetector PROPERTIES LABELS "case" TIMEOUT 900)

# Opt-in (label full, ./Alltest --with-full): a 0.01 s stretch of each case
# at the study's full scale, which pours the whole bed first; reports the
# throughput docs/cluster.md extrapolates (tests/cases/fullstretch.sh).
# Case 1 (about 270,000 beads) on 2 ranks, the others on 1. Cases 4 and 5
# have case 2's bed (the same beads, walls and pour: only the gas differs),
# so they run after case 2's stretch and take its poured bed
# (BEDFLOW_REUSE_BED; its stamp still decides: a bed poured with other
# inputs, or none, and they pour their own)
foreach(c case1 case2 case3 case4 case5)
    set(args "")
    if(c STREQUAL "case1")
        set(args -np 2)
    endif()
    add_test(NAME case.packedBed.${c}.fullStretch
             COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/fullstretch.sh ${c} ${CASE_WORK}/packedBed/${c}-full 0.01 ${args})
    set_tests_properties(case.packedBed.${c}.fullStretch PROPERTIES LABELS "full" TIMEOUT 36000)
    if(c STREQUAL "case1")
        set_tests_properties(case.packedBed.${c}.fullStretch PROPERTIES LABELS "full;parallel" PROCESSORS 2)
    elseif(c STREQUAL "case4" OR c STREQUAL "case5")
        set_tests_properties(case.packedBed.${c}.fullStretch PROPERTIES DEPENDS case.packedBed.case2.fullStretch
                             ENVIRONMENT "BEDFLOW_REUSE_BED=${CASE_WORK}/packedBed/case2-full")
    endif()
endforeach()

# Cases 1, 2 and 3 in quick mode, each checked by its Allrun (mass balance
# exact, CSV headers, plots). Case 2 (the README's main job) is in the
# default tier; cases 1 (2 ranks, about 100,000 alumina beads poured) and 3
# take 30 and 10 minutes and are in the long tier (./Alltest --long). How
# their shares compare with the study's ordering is a report that ./Alltest
# prints at its end (tests/report/study-report), not a test.
foreach(c case1 case2 case3)
    set(args)
    set(labels "case;smoke;long")
    if(c STREQUAL "case1")
        set(args -np 2)
        set(labels "case;smoke;long;parallel")
    elseif(c STREQUAL "case2")
        set(labels "case;smoke")
    endif()
    add_test(NAME case.packedBed.${c}.quick
             COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/tutorial.sh tutorials/packedBed/${c} ${CASE_WORK}/packedBed/${c}-quick ${args})
    set_tests_properties(case.packedBed.${c}.quick PROPERTIES LABELS "${labels}" TIMEOUT 3600
                         FIXTURES_SETUP packedBed_${c}_quick)
endforeach()
# case 1's pour (114854 alumina beads) takes 26 min alone and its whole quick
# run about 35; beside other jobs on the 2 cores it passed an hour
set_tests_properties(case.packedBed.case1.quick PROPERTIES TIMEOUT 7200)
# ParaView on the finished case-2 quick run (1202 fines spread over the
# areas, where the smoke run's 14 sit in area 1): the same checks
add_test(NAME case.paraview.packedBed.quick
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/../paraview/paraview.sh
                 ${CASE_WORK}/packedBed/case2-quick ${CASE_WORK}/packedBed/case2-quick/paraview.png)
set_tests_properties(case.paraview.packedBed.quick PROPERTIES LABELS "case;paraview;validation" TIMEOUT 300
                     SKIP_RETURN_CODE 77 FIXTURES_REQUIRED packedBed_case2_quick)

# The longest default-tier tests start first (ctest -j schedules by COST when
# it has no timings of its own yet, as on a clean clone)
set_tests_properties(case.packedBed.case2.quick PROPERTIES COST 300)
set_tests_properties(case.packedBed.blockageDetector PROPERTIES COST 100)
# In the long tier the serial cases 3 quick and the settling's full variant
# start first, so that the two-core tests do not leave a core idle while
# they wait for both
set_tests_properties(case.packedBed.case3.quick PROPERTIES COST 900)
