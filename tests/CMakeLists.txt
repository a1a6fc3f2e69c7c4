# Unit tests (GoogleTest) per part, and case-level tests that run the
# executables on small inputs. Labels: unit, case, parallel (MPI); the tier
# (none: the default tier, long, full: ./Alltest --long, --full); the kind.
# Every test carries the kind of check it makes, as a label (docs/testing.md):
#   validation   against an independent reference: an analytic solution, a
#                published correlation, another code, a conservation law
#                between independently computed quantities
#   consistency  a self-comparison: 1 vs N ranks, restart vs uninterrupted,
#                a sum against an algebraically identical one, the solver
#                against the formula it implements
#   smoke        it runs and writes what it promises (files, headers, rows)
#   badInput     bad input is refused with a message naming what is wrong
#   mutation     the suite itself: deliberate faults that tests must catch
# GoogleTest cases carry label unit. A test that matches no rule below stops
# the configuration, so a new test cannot go unlabelled.
set(BEDFLOW_TEST_KINDS   # kind|regex|regex...: the first rule that matches wins
  "mutation|^mutations\\."
  "smoke|runs_voigt|tutorial_orifice_dem_smoke"
  "validation|advisor_gas_terminal_speed"
  "badInput|bad_input|badInput|unit_checks|errorMessages|badRotation|advisor_refuses|advisor_warn_mode|advisor_accepts|driver_interrupt"
  "consistency|consistency\\.|np1VsNp|ranks_1v2|restart|turbulenceLaminar|explicitMomentum|layeredPour|wallProbes|frozen_pairs|frozen_wall|frozen_list|static_bed_same|outputs_continue|staticBedSmoke|coupling\\.gasStep|voigt_matches_hooke|channel\\.np2|jc_fit_contract|sus821l1|shtb_batch|exchange\\.np|momentumExchange"
  "validation|validation\\.|voigt_impact|drop_restitution|holdup_known|sensor_planes|inject_|rolling_contact|contact_force_and|paraview|blockageDetector|extremes|nonOrthogonal|channel\\.serial|singlePhase\\.quick"
  "smoke|smoke|Smoke|quick$|fullStretch|driver_command_line|asan_good_paths|plot_without_gnuplot|peerParse")

# Called last in each test folder, for the tests it defined: the kind label,
# and cores for concurrent runs (./Alltest runs ctest -j <cores>): a test that
# starts MPI ranks takes two, so that it never shares one, and one that
# starts more ranks than cores (4, oversubscribed) takes them all too.
function(bedflow_finish_tests)
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(t IN LISTS tests)
    get_test_property(${t} LABELS labels)
    set(kind "")
    foreach(rule IN LISTS BEDFLOW_TEST_KINDS)
      string(REPLACE "|" ";" parts "${rule}")
      list(POP_FRONT parts k)
      foreach(re IN LISTS parts)
        if(kind STREQUAL "" AND t MATCHES "${re}")
          set(kind ${k})
        endif()
      endforeach()
    endforeach()
    if(kind STREQUAL "")
      message(FATAL_ERROR "test ${t} has no kind: add it to BEDFLOW_TEST_KINDS in tests/CMakeLists.txt")
    endif()
    list(APPEND labels ${kind})
    set_tests_properties(${t} PROPERTIES LABELS "${labels}")
    # (the 1-vs-N comparisons only read the runs: label parallel, one core)
    if("parallel" IN_LIST labels AND NOT t MATCHES "np1VsNp")
      set_tests_properties(${t} PROPERTIES PROCESSORS 2)
    endif()
  endforeach()
endfunction()

add_subdirectory(coupling)
add_subdirectory(material_analysis)
add_subdirectory(liggghts_plugins)
add_subdirectory(cases)

