# Packed-bed tutorials (issue 6), included from tests/cases/CMakeLists.txt.
# case2 in smoke mode: pour of a thin model-B bed, a few coupled CFD steps;
# checks the fines' exact mass balance, the CSV headers and the injection
# count (tests/cases/packedbed.sh). About 15 s on one core.
if(NOT DEFINED CASE_WORK)
    set(CASE_WORK "${PROJECT_BINARY_DIR}/case-tests")
endif()
add_test(NAME case.packedBed.case2.smoke
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/packedbed.sh ${CASE_WORK}/packedBed/case2-smoke)
set_tests_properties(case.packedBed.case2.smoke PROPERTIES LABELS "case" TIMEOUT 300)
