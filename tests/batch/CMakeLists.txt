# `hamilton batch --slurm` on a real one-node Slurm cluster (slurm-wlm and munge, started and
# stopped by the test itself). Skipped with a message when the packages are absent.
add_test(NAME batch_slurm_array
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:hamilton>
                 ${CMAKE_CURRENT_BINARY_DIR}/slurm)
set_tests_properties(batch_slurm_array PROPERTIES LABELS batch SKIP_RETURN_CODE 77 TIMEOUT 900)
