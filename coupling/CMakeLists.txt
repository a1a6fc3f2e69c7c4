# coupling/: the CFD-DEM exchange, free of OpenFOAM and LIGGGHTS headers
# (core), so that it is unit-testable alone.
add_library(bedflow_coupling SHARED
    core/src/drag/DragLaw.cpp
    core/src/drag/SingleSphereLaws.cpp
    core/src/drag/DenseLaws.cpp
    core/src/drag/DragLawRegistry.cpp
    core/src/voidFraction/SubPoints.cpp
    core/src/exchange/ParticleExchange.cpp
)
target_include_directories(bedflow_coupling PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core/include>)
target_link_libraries(bedflow_coupling PUBLIC MPI::MPI_CXX)

# coupling/liggghts: the hosted LIGGGHTS instance and the coupling force fix;
# LIGGGHTS headers stay inside this library's sources.
add_library(bedflow_liggghts_coupling SHARED
    liggghts/DemSession.cpp
    liggghts/FixCouplingForce.cpp
    ${PROJECT_SOURCE_DIR}/liggghts_plugins/common/flush_on_abort.cpp
)
target_include_directories(bedflow_liggghts_coupling PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/liggghts>)
target_link_libraries(bedflow_liggghts_coupling PUBLIC bedflow_coupling PRIVATE bedflow_liggghts)
