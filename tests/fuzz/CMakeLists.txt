# The README's fuzzing recipe as a test, so that it cannot rot: scripts/fuzz.sh configures a clang
# build of hamilton_core and the libFuzzer targets (ASan + UBSan) in build/fuzz and runs each target
# for a few seconds on the real files of ../shared/data. Skipped (exit 77) without clang or the data.
add_test(NAME fuzz_recipe
         COMMAND sh ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh 5 ${PROJECT_BINARY_DIR}/fuzz)
set_tests_properties(fuzz_recipe PROPERTIES LABELS fuzz SKIP_RETURN_CODE 77 TIMEOUT 1800)
