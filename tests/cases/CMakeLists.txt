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

# Fixed lattice bed: the solver's pressure drop against Ergun's equation,
# which its Gidaspow drag law is below alpha_f 0.8 (so a consistency check of
# the fixed-bed path, not a validation), and the bed's momentum balance,
# serial and on 2 ranks (same probes within 1e-8)
add_test(NAME case.consistency.fixedBedErgun.serial
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tutorial.sh
                 tutorials/validation/fixedBedErgun ${CASE_WORK}/fixedBedErgun/serial)
add_test(NAME case.consistency.fixedBedErgun.np2
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tutorial.sh
                 tutorials/validation/fixedBedErgun ${CASE_WORK}/fixedBedErgun/np2 -np 2)
add_test(NAME case.consistency.fixedBedErgun.np1VsNp2
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/compare_probes.py
                 ${CASE_WORK}/fixedBedErgun/serial ${CASE_WORK}/fixedBedErgun/np2 p 1e-8)
set_tests_properties(case.consistency.fixedBedErgun.serial PROPERTIES
    LABELS "case" FIXTURES_SETUP fixedBedSerial TIMEOUT 300)
set_tests_properties(case.consistency.fixedBedErgun.np2 PROPERTIES
    LABELS "case;parallel" FIXTURES_SETUP fixedBedNp2 TIMEOUT 300)
set_tests_properties(case.consistency.fixedBedErgun.np1VsNp2 PROPERTIES
    LABELS "case;parallel" FIXTURES_REQUIRED "fixedBedSerial;fixedBedNp2" TIMEOUT 60)

add_test(NAME case.coupling.badInput
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coupling_errors.sh ${CASE_WORK}/couplingErrors)
set_tests_properties(case.coupling.badInput PROPERTIES LABELS "case" TIMEOUT 300)
# The gas on its own step (adjustTimeStep yes with LIGGGHTS): whole DEM steps,
# the plan's rules, landing on write and end times, a resume taking the same
# steps; a writeInterval the steps cannot land on is refused
add_test(NAME case.coupling.gasStep
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gas_step.sh ${CASE_WORK}/gasStep)
set_tests_properties(case.coupling.gasStep PROPERTIES LABELS "case;parallel" TIMEOUT 300)

# Coupled settling (demPimpleFoam hosting LIGGGHTS): terminal velocity against
# Schiller-Naumann (the tutorial's own check), exact momentum exchange, and 1
# vs 2 ranks with CFD (z) and DEM (x) decompositions that do not match, so the
# particle crosses CFD ranks.
set(SETTLING ${CASE_WORK}/settling)
add_test(NAME case.validation.settling.quick
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tutorial.sh
                 tutorials/validation/settling ${SETTLING}/quick)
add_test(NAME case.consistency.settling.momentumExchange
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_coupling.py momentum
                 ${SETTLING}/quick/runs/d0.388_r0.3_SN/log.demPimpleFoam)
# The particle's momentum change (LIGGGHTS' integration) against the impulse
# of the gas force demPimpleFoam sent and of its weight, on the quick run and
# on 2 and 4 ranks (the force routed across CFD and DEM ranks that do not
# match); the tolerance is the inputs' rounding (check_coupling.py)
add_test(NAME case.validation.settling.particleMomentum
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_coupling.py particleMomentum
                 ${SETTLING}/quick/runs/d0.388_r0.3_SN)
set_tests_properties(case.validation.settling.particleMomentum PROPERTIES
    LABELS "case" FIXTURES_REQUIRED settlingQuick TIMEOUT 60)
foreach(np 2 4)
  add_test(NAME case.validation.settling.particleMomentum.np${np}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_coupling.py particleMomentum
                   ${SETTLING}/np${np}/runs/d0.388_r0.3_SN)
  set_tests_properties(case.validation.settling.particleMomentum.np${np} PROPERTIES
      LABELS "case" FIXTURES_REQUIRED settlingNp${np} TIMEOUT 60)
endforeach()
# A tutorial copied out of the tree and run without etc/bashrc stops at
# once with a message instead of running on without its functions
# A diverging gas solution (negative viscosity) stops with a message naming
# the last written time, with adjustTimeStep and with a fixed step
add_test(NAME case.badInput.divergingGas
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/divergence.sh ${CASE_WORK}/divergingGas)
set_tests_properties(case.badInput.divergingGas PROPERTIES LABELS "case" TIMEOUT 1300)
add_test(NAME case.badInput.runFunctionsMissing
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runfunctions_missing.sh ${CASE_WORK}/runFunctionsMissing)
set_tests_properties(case.badInput.runFunctionsMissing PROPERTIES LABELS "case" TIMEOUT 120)

# Total momentum of gas and fines in a box periodic on every side, no
# gravity: what the fines lose the gas must gain, each side computed on its
# own (the gas's fields, LIGGGHTS' velocities), within the bound the solver
# tolerances leave (4e-8 of the exchanged momentum; the tutorial's
# checkMomentum derives it); serial and on 2 and 4 ranks
add_test(NAME case.validation.momentumConservation
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tutorial.sh
                 tutorials/validation/periodicMomentum ${CASE_WORK}/periodicMomentum/np1)
set_tests_properties(case.validation.momentumConservation PROPERTIES LABELS "case" TIMEOUT 300)
foreach(np 2 4)
  add_test(NAME case.validation.momentumConservation.np${np}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tutorial.sh
                   tutorials/validation/periodicMomentum ${CASE_WORK}/periodicMomentum/np${np} -np ${np})
  set_tests_properties(case.validation.momentumConservation.np${np} PROPERTIES
      LABELS "case;parallel" TIMEOUT 300)
endforeach()
add_test(NAME case.smoke.settling.np1
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tutorial.sh
                 tutorials/validation/settling ${SETTLING}/np1 --smoke)
add_test(NAME case.smoke.settling.np2
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tutorial.sh
                 tutorials/validation/settling ${SETTLING}/np2 --smoke -np 2)
add_test(NAME case.smoke.settling.np4
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tutorial.sh
                 tutorials/validation/settling ${SETTLING}/np4 --smoke -np 4)
add_test(NAME case.consistency.settling.np1VsNp2
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_coupling.py trajectories
                 ${SETTLING}/np1/runs/d0.388_r0.3_SN ${SETTLING}/np2/runs/d0.388_r0.3_SN 1e-8)
add_test(NAME case.consistency.settling.np1VsNp4
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_coupling.py trajectories
                 ${SETTLING}/np1/runs/d0.388_r0.3_SN ${SETTLING}/np4/runs/d0.388_r0.3_SN 1e-8)
set_tests_properties(case.smoke.settling.np4 PROPERTIES
    LABELS "case;parallel" FIXTURES_SETUP settlingNp4 TIMEOUT 300)
set_tests_properties(case.consistency.settling.np1VsNp4 PROPERTIES
    LABELS "case;parallel" FIXTURES_REQUIRED "settlingNp1;settlingNp4" TIMEOUT 60)
set_tests_properties(case.validation.settling.quick PROPERTIES
    LABELS "case" FIXTURES_SETUP settlingQuick TIMEOUT 1200 COST 200)
set_tests_properties(case.consistency.settling.momentumExchange PROPERTIES
    LABELS "case" FIXTURES_REQUIRED settlingQuick TIMEOUT 60)
set_tests_properties(case.smoke.settling.np1 PROPERTIES
    LABELS "case" FIXTURES_SETUP settlingNp1 TIMEOUT 300)
set_tests_properties(case.smoke.settling.np2 PROPERTIES
    LABELS "case;parallel" FIXTURES_SETUP settlingNp2 TIMEOUT 300)
set_tests_properties(case.consistency.settling.np1VsNp2 PROPERTIES
    LABELS "case;parallel" FIXTURES_REQUIRED "settlingNp1;settlingNp2" TIMEOUT 60)

# Ergun through a DEM-poured bed (poured by liggghts-bedflow, then fixed):
# Gidaspow within 5 %, Koch-Hill and Beetstra within 20 %, momentum balance
# within 1 % (the tutorial's own checks); 1, 2 and 4 ranks (4 oversubscribed)
# give the same inlet pressure history within 1e-8.
set(ERGUN ${CASE_WORK}/ergun)
add_test(NAME case.validation.ergun.quick
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tutorial.sh tutorials/validation/ergun ${ERGUN}/quick)
set_tests_properties(case.validation.ergun.quick PROPERTIES LABELS "case" TIMEOUT 900)
# The bed is poured once, by the serial smoke run, and offered to the others
# (its stamp still decides: in.pour or liggghts-bedflow changed, and a run
# pours its own)
set_tests_properties(case.validation.ergun.quick PROPERTIES
    ENVIRONMENT "BEDFLOW_REUSE_BED=${ERGUN}/np1" FIXTURES_REQUIRED ergunNp1)
foreach(np 1 2 4)
  if(np EQUAL 1)
    set(args --smoke)
  else()
    set(args --smoke -np ${np})
  endif()
  add_test(NAME case.smoke.ergun.np${np}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tutorial.sh tutorials/validation/ergun ${ERGUN}/np${np} ${args})
  set_tests_properties(case.smoke.ergun.np${np} PROPERTIES
      LABELS "case;parallel" FIXTURES_SETUP ergunNp${np} TIMEOUT 600)
  if(np EQUAL 1)
    set_tests_properties(case.smoke.ergun.np1 PROPERTIES LABELS "case")
  else()
    set_tests_properties(case.smoke.ergun.np${np} PROPERTIES
        ENVIRONMENT "BEDFLOW_REUSE_BED=${ERGUN}/np1" FIXTURES_REQUIRED ergunNp1)
  endif()
endforeach()
foreach(np 2 4)
  add_test(NAME case.consistency.ergun.np1VsNp${np}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_coupling.py inletPressure
                   ${ERGUN}/np1/runs/U0.88_Gidaspow ${ERGUN}/np${np}/runs/U0.88_Gidaspow 1e-8)
  set_tests_properties(case.consistency.ergun.np1VsNp${np} PROPERTIES
      LABELS "case;parallel" FIXTURES_REQUIRED "ergunNp1;ergunNp${np}" TIMEOUT 60)
endforeach()

# Packed-bed tutorials (their own file)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/packedBed.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/packedBed.cmake)
endif()

# Batch settling of a suspension against Richardson-Zaki (the tutorial's own
# check, 10 %), and a short run on 2 ranks (collisions make many-particle
# trajectories rank-dependent at round-off, so only that it runs is checked)
add_test(NAME case.validation.hinderedSettling.quick
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tutorial.sh
                 tutorials/validation/hinderedSettling ${CASE_WORK}/hinderedSettling/quick)
add_test(NAME case.smoke.hinderedSettling.np2
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tutorial.sh
                 tutorials/validation/hinderedSettling ${CASE_WORK}/hinderedSettling/np2 --smoke -np 2)
set_tests_properties(case.validation.hinderedSettling.quick PROPERTIES LABELS "case" TIMEOUT 900)
set_tests_properties(case.smoke.hinderedSettling.np2 PROPERTIES
    LABELS "case;parallel" TIMEOUT 300)

# Coupled restart: stop at a write time, startFrom latestTime, same result
add_test(NAME case.coupling.restart
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/restart.sh ${CASE_WORK}/restart)
set_tests_properties(case.coupling.restart PROPERTIES LABELS "case" TIMEOUT 300)

# Particles outside the mesh are counted and reported (in coupling_errors.sh)

# Explicit momentum coupling: the gas source and the particle drag use the
# same (start-of-step) gas velocity, so momentum is exchanged exactly too
add_test(NAME case.coupling.explicitMomentum
         COMMAND bash -c "set -e; rm -rf ${CASE_WORK}/explicit; mkdir -p ${CASE_WORK}/explicit; cp -r ${PROJECT_SOURCE_DIR}/tutorials/validation/settling ${CASE_WORK}/explicit/tut; cd ${CASE_WORK}/explicit/tut; ./settling.py make e 0.388e-3 0.3 SchillerNaumann 0.02 divided 2 1 explicit; cd runs/e; blockMesh > log.blockMesh 2>&1; demPimpleFoam > log.demPimpleFoam 2>&1; /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_coupling.py momentum log.demPimpleFoam")
set_tests_properties(case.coupling.explicitMomentum PROPERTIES LABELS "case" TIMEOUT 300)

# Numerical extremes: refused outside the supported range (soft
# spring, DEM step at 2x the advisor's limit, alpha_f below the floor),
# bounded and within 10 % of Richardson-Zaki at its ends
add_test(NAME case.coupling.extremes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/extremes.sh ${CASE_WORK}/extremes)
set_tests_properties(case.coupling.extremes PROPERTIES LABELS "case" TIMEOUT 600)

# bench/peer: the DPMFoam side's Richardson-Zaki error parse, on a synthetic
# case (sampling window, region and file layout; refuses bad input)
add_test(NAME case.bench.peerParse
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/peer_parse.py ${CASE_WORK}/peerParse)
set_tests_properties(case.bench.peerParse PROPERTIES LABELS "case" TIMEOUT 60)

# The orifice with gas only (tutorials/orifice/singlePhase, the tutorial's own
# checks): flow in = flow out, the mesh's prism area, and the steady prism
# pressure drop against the Borda-Carnot expansion loss at the mesh's own
# areas; quick mode on 2 ranks (long tier: 2.5 minutes of both cores),
# smoke serially
add_test(NAME case.orifice.singlePhase.quick.np2
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tutorial.sh
                 tutorials/orifice/singlePhase ${CASE_WORK}/orifice/singlePhase/quick -np 2)
add_test(NAME case.orifice.singlePhase.smoke
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tutorial.sh
                 tutorials/orifice/singlePhase ${CASE_WORK}/orifice/singlePhase/smoke --smoke)
set_tests_properties(case.orifice.singlePhase.quick.np2 PROPERTIES LABELS "case;parallel;long" TIMEOUT 1200)
set_tests_properties(case.orifice.singlePhase.smoke PROPERTIES LABELS "case" TIMEOUT 300)

# The coupled single fine in the orifice (tutorials/orifice/singleParticle,
# smoke: member 0 from each of A-F and the two drops from F, for a few
# milliseconds each, the outputs checked by orifice.py check), then the exact
# momentum exchange on the updraft run, where the fine sits in a moving gas
# with its volume spread over the 0.5-1 mm cells it overlaps
add_test(NAME case.orifice.singleParticle.smoke
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tutorial.sh
                 tutorials/orifice/singleParticle ${CASE_WORK}/orifice/singleParticle/smoke --smoke)
add_test(NAME case.orifice.singleParticle.momentumExchange
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_coupling.py momentum
                 ${CASE_WORK}/orifice/singleParticle/smoke/runs/F_e0.95_updraft_m0/log.demPimpleFoam)
set_tests_properties(case.orifice.singleParticle.smoke PROPERTIES LABELS "case" TIMEOUT 600
    FIXTURES_SETUP orificeSingleParticleSmoke COST 80)
set_tests_properties(case.orifice.singleParticle.momentumExchange PROPERTIES LABELS "case"
    FIXTURES_REQUIRED orificeSingleParticleSmoke)

# OpenFOAM's turbulence models in demPimpleFoam (constant/turbulenceProperties):
# the turbulent channel against pimpleFoam (1e-8) and its momentum balance
# (wall-function stress = h dp/dx, 1 %; Dean's correlation is reported, not
# judged), and laminar Stokes through the models against the solver's own
# viscous term (1e-12)
add_test(NAME case.validation.turbulentChannel
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tutorial.sh
                 tutorials/validation/turbulentChannel ${CASE_WORK}/turbulentChannel)
add_test(NAME case.coupling.turbulenceLaminar
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/turbulence_laminar.sh ${CASE_WORK}/turbulenceLaminar)
set_tests_properties(case.validation.turbulentChannel case.coupling.turbulenceLaminar
    PROPERTIES LABELS "case" TIMEOUT 300)

# 30 fines dropped together above the orifice (tutorials/orifice/multiParticle,
# smoke: a few milliseconds in still air and in the updraft), then the exact
# momentum exchange of the updraft run with 30 spread kernels
add_test(NAME case.orifice.multiParticle.smoke
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tutorial.sh
                 tutorials/orifice/multiParticle ${CASE_WORK}/orifice/multiParticle/smoke --smoke)
add_test(NAME case.orifice.multiParticle.momentumExchange
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_coupling.py momentum
                 ${CASE_WORK}/orifice/multiParticle/smoke/runs/updraft/log.demPimpleFoam)
set_tests_properties(case.orifice.multiParticle.smoke PROPERTIES LABELS "case" TIMEOUT 600
    FIXTURES_SETUP orificeMultiParticleSmoke)
set_tests_properties(case.orifice.multiParticle.momentumExchange PROPERTIES LABELS "case"
    FIXTURES_REQUIRED orificeMultiParticleSmoke)

# The two pressure-gradient forms on a non-orthogonal mesh (a duct sheared
# by 5.7 degrees), 6 and 12 cells across: the difference from pimpleFoam
# at least halves with the cell; faceFlux also equals DPMFoam with an
# empty cloud (1e-8)
add_test(NAME case.coupling.nonOrthogonalCellCentred
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/nonorthogonal.sh ${CASE_WORK}/nonOrthogonal cellCentred)
set_tests_properties(case.coupling.nonOrthogonalCellCentred PROPERTIES LABELS "case" TIMEOUT 600 COST 20)
add_test(NAME case.coupling.nonOrthogonalFaceFlux
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/nonorthogonal.sh ${CASE_WORK}/nonOrthogonalFaceFlux faceFlux)
set_tests_properties(case.coupling.nonOrthogonalFaceFlux PROPERTIES LABELS "case" TIMEOUT 600 COST 30)

# Long tier (./Alltest --long): the settling validation's full variant
# (0.596 mm at d/dx 0.3, Gidaspow, explicit coupling; all judged), and the mutation check:
# deliberate faults in the production code, each of which a named
# default-tier test must catch (tests/mutations/run; a scratch copy is built
# and tested once per fault, 1-3 hours)
add_test(NAME case.validation.settling.full
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tutorial.sh
                 tutorials/validation/settling ${SETTLING}/full --full)
set_tests_properties(case.validation.settling.full PROPERTIES LABELS "case;long" TIMEOUT 3600 COST 600)
add_test(NAME mutations.defaultTierCatchesFaults
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/mutations/run --work ${PROJECT_BINARY_DIR}/mutations)
set_tests_properties(mutations.defaultTierCatchesFaults PROPERTIES LABELS "long;parallel" TIMEOUT 14400)

bedflow_finish_tests()
