# Unit tests (GoogleTest) per part, and case-level tests that run the
# executables on small inputs. Labels: unit, case, parallel.
add_subdirectory(coupling)
add_subdirectory(material_analysis)
add_subdirectory(liggghts_plugins)
add_subdirectory(cases)
