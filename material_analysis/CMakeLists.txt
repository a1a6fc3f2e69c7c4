# material_analysis: tensile / split Hopkinson tensile bar data reduction and
# Johnson-Cook fitting. Library bedflow_material and CLI material-analysis.
# Needs (Debian): libeigen3-dev libceres-dev nlohmann-json3-dev libcli11-dev
# libfmt-dev libpng-dev; optional at run time: gnuplot-nox (for --plot).
find_package(Ceres 2.0 REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(fmt REQUIRED)

set(BEDFLOW_MATERIAL_SOURCES
  src/InputError.cpp
  src/CsvTable.cpp
  src/JohnsonCookLaw.cpp
  src/FlowCurve.cpp
  src/JohnsonCookFit.cpp
  src/JohnsonCookFracture.cpp
  src/ModifiedJohnsonCook.cpp
  src/Smoothing.cpp
  src/TensileTest.cpp
  src/TensileTestSynth.cpp
  src/SpecimenLaw.cpp
  src/ShtbRig.cpp
  src/BarSignal.cpp
  src/ShtbReduction.cpp
  src/ShtbSynth.cpp
  src/SpecimenChain.cpp
  src/PochhammerChree.cpp
  src/Sensitivity.cpp
  src/GrayImage.cpp
  src/DimpleAnalysis.cpp
  src/DimpleImageSynth.cpp
)

add_library(bedflow_material SHARED ${BEDFLOW_MATERIAL_SOURCES})
target_include_directories(bedflow_material PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(bedflow_material
  PUBLIC Eigen3::Eigen
  PRIVATE Ceres::ceres nlohmann_json::nlohmann_json PNG::PNG fmt::fmt)

set(MATERIAL_ANALYSIS_APP_SOURCES
  app/main.cpp
  app/Plot.cpp
  app/Outputs.cpp
  app/JcFitCommand.cpp
  app/FractureCommand.cpp
  app/TensileCommand.cpp
  app/SynthCommand.cpp
  app/ShtbCommand.cpp
  app/SensitivityCommand.cpp
  app/DimplesCommand.cpp
)
add_executable(material-analysis ${MATERIAL_ANALYSIS_APP_SOURCES})
target_link_libraries(material-analysis PRIVATE bedflow_material CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)

# A sanitized copy of the CLI, built from the same sources, for the bad-input
# tests (no crash, no undefined behaviour under AddressSanitizer and UBSan).
# Unoptimised: its inputs are small, and at -O1 it took three times as long
# to compile (docs/testing.md, build times).
if(BEDFLOW_BUILD_TESTS)
  add_executable(material-analysis-asan ${BEDFLOW_MATERIAL_SOURCES} ${MATERIAL_ANALYSIS_APP_SOURCES})
  target_include_directories(material-analysis-asan PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_options(material-analysis-asan PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer -O0 -g)
  target_link_options(material-analysis-asan PRIVATE -fsanitize=address,undefined)
  target_link_libraries(material-analysis-asan PRIVATE Eigen3::Eigen Ceres::ceres nlohmann_json::nlohmann_json
    PNG::PNG fmt::fmt CLI11::CLI11)
endif()

# The bench (bench/material_analysis): J-C fit and SHTB reduction timings.
add_executable(material-analysis-bench ${PROJECT_SOURCE_DIR}/bench/material_analysis/MaterialAnalysisBench.cpp)
target_link_libraries(material-analysis-bench PRIVATE bedflow_material)
