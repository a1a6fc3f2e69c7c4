# Case-level tests: tutorials run in scratch copies under the build tree.
# They need the OpenFOAM kit environment (etc/bashrc) and the wmake-built
# demPimpleFoam, which Allwmake builds after CMake.
set(CASE_WORK "${PROJECT_BINARY_DIR}/case-tests")

add_test(NAME case.smoke.channel.serial
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/channel.sh ${CASE_WORK}/channel serial)
add_test(NAME case.smoke.channel.np2
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/channel.sh ${CASE_WORK}/channel parallel)
set_tests_properties(case.smoke.channel.serial PROPERTIES
    LABELS "case" FIXTURES_SETUP channelSerial TIMEOUT 300)
set_tests_properties(case.smoke.channel.np2 PROPERTIES
    LABELS "case;parallel" FIXTURES_REQUIRED channelSerial TIMEOUT 300)

add_test(NAME case.setup.errorMessages
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/setup_errors.sh ${CASE_WORK}/setupErrors)
set_tests_properties(case.setup.errorMessages PROPERTIES LABELS "case" TIMEOUT 120)
