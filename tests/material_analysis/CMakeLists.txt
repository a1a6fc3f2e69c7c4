# material_analysis tests: GoogleTest unit tests (label unit) and case-level
# CLI tests (label case), including bad inputs run against the ASan/UBSan
# build of the CLI.
find_package(PNG REQUIRED) # the PNG round-trip test writes a PNG
add_executable(material_analysis_unit_tests
  JohnsonCookLawTest.cpp
  JohnsonCookFitTest.cpp
  TensileTestTest.cpp
  CsvTableTest.cpp
  ShtbTest.cpp
  ShtbIndependentRecordTest.cpp
  JohnsonCookBootstrapTest.cpp
  JohnsonCookFractureTest.cpp
  JohnsonCookAdiabaticTest.cpp
  SensitivityAndDimplesTest.cpp
)
target_link_libraries(material_analysis_unit_tests PRIVATE bedflow_material PNG::PNG GTest::gtest_main)
gtest_discover_tests(material_analysis_unit_tests
  TEST_PREFIX "material."
  PROPERTIES LABELS unit)

# Bad inputs, each run against the ASan/UBSan build of the CLI: non-zero
# exit (2 = input error, 100-115 = option error), no sanitizer report, and a
# message that names the file/line/key and what is allowed (the regex).
set(MA_BAD ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs)
set(MA_OUT ${CMAKE_CURRENT_BINARY_DIR}/bad_input_outputs)
file(MAKE_DIRECTORY ${MA_OUT})
set(MA_JC jc-fit --reference-rate 2.8e-4 --reference-temperature 293 --melting-temperature 1700 --out ${MA_OUT}/fit.json)
function(material_bad_input name regex)
  add_test(NAME material.bad_input.${name}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_input_error.sh "${regex}" $<TARGET_FILE:material-analysis-asan> ${ARGN}
    WORKING_DIRECTORY ${MA_BAD})
  set_tests_properties(material.bad_input.${name} PROPERTIES LABELS case
    ENVIRONMENT "ASAN_OPTIONS=exitcode=90:detect_leaks=1;UBSAN_OPTIONS=halt_on_error=1:exitcode=91:print_stacktrace=1")
endfunction()
material_bad_input(manifest_missing_column "manifest_missing_column.csv line 1: missing column 'temperature'.*required columns: file,strain_rate,temperature"
  ${MA_JC} --curves manifest_missing_column.csv)
material_bad_input(curve_nan "curve_nan.csv line 4, column true_stress_MPa: 'nan' is not allowed; allowed: a finite number"
  ${MA_JC} --curves manifest_nan.csv)
material_bad_input(curve_empty "curve_empty.csv: '\\(empty file\\)' is not allowed; allowed: a header line 'plastic_strain,true_stress_MPa'"
  ${MA_JC} --curves manifest_empty.csv)
material_bad_input(manifest_negative_rate "manifest_negative_rate.csv line 3, column strain_rate: '-350' is not allowed; allowed: a strain rate > 0 \\(1/s\\)"
  ${MA_JC} --curves manifest_negative_rate.csv)
material_bad_input(manifest_missing_file "manifest_missing_file.csv line 2, column file: 'no_such_curve.csv' is not allowed; allowed: a readable curve file"
  ${MA_JC} --curves manifest_missing_file.csv)
material_bad_input(manifest_temperature_above_melting "manifest_hot.csv line 2, column temperature: '1800' is not allowed; allowed: an absolute temperature in K, 0 < T < melting"
  ${MA_JC} --curves manifest_hot.csv)
material_bad_input(unknown_option "not expected: --frobnicate"
  ${MA_JC} --curves manifest_ok.csv --frobnicate)
material_bad_input(unknown_model "--model: bogus not in \\{original,modified\\}"
  ${MA_JC} --curves manifest_ok.csv --model bogus)
material_bad_input(melting_below_reference "key 'melting-temperature': '250.*allowed: a finite temperature above the reference temperature 293"
  jc-fit --reference-rate 2.8e-4 --reference-temperature 293 --melting-temperature 250 --out ${MA_OUT}/fit.json --curves manifest_ok.csv)
material_bad_input(negative_reference_rate "key 'reference-rate': '-1.*allowed: a finite strain rate > 0 \\(1/s\\)"
  jc-fit --reference-rate=-1 --reference-temperature 293 --melting-temperature 1700 --out ${MA_OUT}/fit.json --curves manifest_ok.csv)
material_bad_input(record_time_not_increasing "record_time_backwards.csv line 5, column time_s: '1.5e-06' is not allowed; allowed: values that increase strictly"
  shtb --rig rig_ok.json --out ${MA_OUT}/s.csv --record record_time_backwards.csv)
material_bad_input(record_text_value "record_text.csv line 4, column gauge_1: 'abc' is not allowed; allowed: a finite number"
  shtb --rig rig_ok.json --out ${MA_OUT}/s.csv --record record_text.csv)
material_bad_input(record_short_row "record_short_row.csv line 3: .*allowed: 4 comma-separated values"
  shtb --rig rig_ok.json --out ${MA_OUT}/s.csv --record record_short_row.csv)
material_bad_input(record_missing_gauge "record_missing_gauge.csv line 1: missing column 'gauge_2'"
  shtb --rig rig_ok.json --out ${MA_OUT}/s.csv --record record_missing_gauge.csv)
material_bad_input(record_too_short "record_ok.csv: '2 rows' is not allowed; allowed: at least 16 samples"
  shtb --rig rig_ok.json --out ${MA_OUT}/s.csv --record record_ok.csv)
material_bad_input(rig_zero_gauge_length "rig_zero_gauge_length.json, key 'specimen.gauge_length_m': '0.0' is not allowed; allowed: a finite number > 0 \\(m\\)"
  shtb --rig rig_zero_gauge_length.json --out ${MA_OUT}/s.csv --record record_ok.csv)
material_bad_input(rig_unknown_key "rig_typo.json, key 'bar.diamter_m'.*valid keys are: .*diameter_m"
  shtb --rig rig_typo.json --out ${MA_OUT}/s.csv --record record_ok.csv)
material_bad_input(rig_unknown_bridge "rig_bad_bridge.json, key 'bridge.type': '\"third\"' is not allowed; allowed: one of full, half, quarter"
  shtb --rig rig_bad_bridge.json --out ${MA_OUT}/s.csv --record record_ok.csv)
material_bad_input(rig_missing_key "rig_missing_modulus.json: missing key 'bar.modulus_Pa'; allowed: a number \\(Pa\\)"
  shtb --rig rig_missing_modulus.json --out ${MA_OUT}/s.csv --record record_ok.csv)
material_bad_input(rig_negative_modulus "rig_negative_modulus.json, key 'bar.modulus_Pa': '-194000000000.0' is not allowed; allowed: a finite number > 0"
  shtb --rig rig_negative_modulus.json --out ${MA_OUT}/s.csv --record record_ok.csv)
material_bad_input(rig_three_input_gauges "rig_three_input_gauges.json, key 'gauges': 3 input-bar .*allowed: exactly two on the input bar"
  shtb --rig rig_three_input_gauges.json --out ${MA_OUT}/s.csv --record record_ok.csv)
material_bad_input(rig_not_json "rig_not_json.json: not valid JSON .*line 1, column 30"
  shtb --rig rig_not_json.json --out ${MA_OUT}/s.csv --record record_ok.csv)
material_bad_input(voltage_without_bridge "rig_ok.json: missing key 'bridge' needed for --signal voltage; allowed:"
  shtb --rig rig_ok.json --out ${MA_OUT}/s.csv --record record_ok.csv --signal voltage)
material_bad_input(tensile_no_rows "tensile_header_only.csv line 2: '\\(no data rows\\)' is not allowed; allowed: at least one data row"
  tensile --curve tensile_header_only.csv)
material_bad_input(image_unknown_format "not_an_image.pgm: unknown image format .*allowed: grayscale PGM \\(P2/P5\\) or PNG"
  dimples --image not_an_image.pgm --scale 0.05 --out ${MA_OUT}/d.csv)
material_bad_input(image_negative_scale "key '--scale': '-0.05.*allowed: a finite image scale > 0"
  dimples --image not_an_image.pgm --scale -0.05 --out ${MA_OUT}/d.csv)
material_bad_input(sensitivity_negative_strain "key '--strains': '-0.2.*allowed: true strains > 0"
  sensitivity --curves manifest_ok.csv --strains 0.05,-0.2 --out ${MA_OUT}/x.json)
material_bad_input(law_unknown_key "law_typo.json, key 'Aa_MPa'.*valid keys are: A_MPa"
  synth quasi-static --law law_typo.json --strain-rate 1 --temperature 293 --out ${MA_OUT}/q.csv)
material_bad_input(synth_negative_rate "key '--strain-rate': '-1.*allowed: a strain rate > 0"
  synth quasi-static --law law_ok.json --strain-rate=-1 --temperature 293 --out ${MA_OUT}/q.csv)

# Case tests: the exact jc-fit contract, and the SUS821L1 tutorial (the
# study's law through synth -> shtb/tensile -> jc-fit vs its reference.json).
add_test(NAME material.case.jc_fit_contract
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/jc_fit_contract.sh $<TARGET_FILE:material-analysis> ${CMAKE_CURRENT_BINARY_DIR}/jc_fit_contract)
add_test(NAME material.case.sus821l1_tutorial
  COMMAND sh -c "./Allclean && ./Allrun"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tutorials/material/sus821l1)
set_tests_properties(material.case.sus821l1_tutorial PROPERTIES
  ENVIRONMENT "MATERIAL_ANALYSIS=$<TARGET_FILE:material-analysis>")
set_tests_properties(material.case.jc_fit_contract material.case.sus821l1_tutorial PROPERTIES LABELS case)

# Unit mistakes named and refused with nothing written, their legitimate
# extremes accepted, --skip-unit-checks honoured; wrong-sign and pulse-less
# records refused; an unwritable --summary leaves no --out behind.
add_test(NAME material.case.unit_checks
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/unit_checks.sh $<TARGET_FILE:material-analysis> ${CMAKE_CURRENT_BINARY_DIR}/unit_checks)
set_tests_properties(material.case.unit_checks PROPERTIES LABELS case)

# Batch reduction with replicate averaging; per-channel bridge calibration.
add_test(NAME material.case.shtb_batch
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/shtb_batch.sh $<TARGET_FILE:material-analysis> ${CMAKE_CURRENT_BINARY_DIR}/shtb_batch)
set_tests_properties(material.case.shtb_batch PROPERTIES LABELS case)

# --plot without gnuplot on PATH: a notice, not a failure (exit 0, fit written).
add_test(NAME material.case.plot_without_gnuplot
  COMMAND /bin/sh -c "out=$(PATH=/nonexistent-for-this-test \"$0\" jc-fit --curves manifest_ok.csv --reference-rate 1 --reference-temperature 293 --melting-temperature 1700 --out \"$1/fit-plot.json\" --plot \"$1/fit.png\" 2>&1) || { echo \"exit code $?: $out\"; exit 1; }; echo \"$out\"; echo \"$out\" | grep -q 'notice: gnuplot not found' && test -s \"$1/fit-plot.json\""
    $<TARGET_FILE:material-analysis> ${MA_OUT}
  WORKING_DIRECTORY ${MA_BAD})
set_tests_properties(material.case.plot_without_gnuplot PROPERTIES LABELS case)

# The good paths under ASan/UBSan too: synth, shtb (strain and voltage),
# tensile, sensitivity, jc-fit (both models), dimples, end to end.
add_test(NAME material.case.asan_good_paths
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/asan_good_paths.sh $<TARGET_FILE:material-analysis-asan>
    ${PROJECT_SOURCE_DIR}/tutorials/material/sus821l1/inputs ${CMAKE_CURRENT_BINARY_DIR}/asan_good_paths)
set_tests_properties(material.case.asan_good_paths PROPERTIES LABELS case
  ENVIRONMENT "ASAN_OPTIONS=exitcode=90:detect_leaks=1;UBSAN_OPTIONS=halt_on_error=1:exitcode=91:print_stacktrace=1")

bedflow_finish_tests()
