# The report's Slurm array run on a one-node Slurm started by the test itself (label slurm:
# tools/test.sh runs it as a stage of its own; skipped, exit 77, where Slurm is missing or its
# daemons cannot run).
add_test(NAME Slurm.ReportArrayWithDependentMerge
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_report_test.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:texmap>)
set_tests_properties(Slurm.ReportArrayWithDependentMerge PROPERTIES
                     LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 600
                     ENVIRONMENT "TEXMAP_CACHE_DIR=${PROJECT_BINARY_DIR}/test-cache")
