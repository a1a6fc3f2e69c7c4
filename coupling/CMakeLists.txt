# coupling/: the CFD-DEM exchange, free of OpenFOAM and LIGGGHTS headers
# (core), so that it is unit-testable alone.
add_library(bedflow_coupling SHARED
    core/src/drag/DragLaw.cpp
    core/src/drag/SingleSphereLaws.cpp
    core/src/drag/DragLawRegistry.cpp
    core/src/voidFraction/SubPoints.cpp
)
target_include_directories(bedflow_coupling PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core/include>)
