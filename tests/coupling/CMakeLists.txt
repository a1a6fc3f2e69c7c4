add_executable(coupling_unit_tests test_drag_laws.cpp test_void_fraction.cpp)
target_link_libraries(coupling_unit_tests PRIVATE bedflow_coupling GTest::gtest_main)
gtest_discover_tests(coupling_unit_tests TEST_PREFIX "coupling." PROPERTIES LABELS unit)
