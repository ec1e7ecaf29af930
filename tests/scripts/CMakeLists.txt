# SPDX-License-Identifier: BSD-3-Clause
# Tests of scripts/: a sweep on a real single-node Slurm started by the test (as root; skipped otherwise).
# Labelled slurm (and long, so that the sanitizer suite, which would start a second Slurm beside it, leaves it
# out).
add_test(NAME test_scripts_slurm_sweep COMMAND bash ${PROJECT_SOURCE_DIR}/tests/scripts/test_slurm_sweep.sh
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(test_scripts_slurm_sweep PROPERTIES ENVIRONMENT "TWINMCS_CLI=$<TARGET_FILE:twinmcs-cli>"
  SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS "slurm;long")
