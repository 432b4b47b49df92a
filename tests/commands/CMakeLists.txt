# The batch commands through the executable: their numbers against the core, the command
# words, help and conventions, column choice, consistency between commands, the bounds on long
# runs, and that no row marked ok holds a non-finite number.
tmbs_add_subject_tests(SLOW command_consistency_test long_runs_test ok_rows_finite_test)
