# Jobs on a real Slurm: one node started on this machine for the test (tests/cluster/slurm_test.sh).
# Labelled `cluster`, so it runs alone with ctest -L cluster; it needs root and scripts/setup's
# Slurm and munge packages.
add_test(NAME cluster.slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:proctex> ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(cluster.slurm PROPERTIES LABELS cluster TIMEOUT 300 RUN_SERIAL TRUE)
