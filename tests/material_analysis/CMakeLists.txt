# material_analysis tests: GoogleTest unit tests (label unit) and case-level
# CLI tests (label case), including bad inputs run against the ASan/UBSan
# build of the CLI.
add_executable(material_analysis_unit_tests
  JohnsonCookLawTest.cpp
  JohnsonCookFitTest.cpp
  TensileTestTest.cpp
  CsvTableTest.cpp
  ShtbTest.cpp
  SensitivityAndDimplesTest.cpp
)
target_link_libraries(material_analysis_unit_tests PRIVATE bedflow_material GTest::gtest_main)
gtest_discover_tests(material_analysis_unit_tests
  TEST_PREFIX "material."
  PROPERTIES LABELS unit)
