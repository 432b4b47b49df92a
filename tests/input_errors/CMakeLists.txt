# Input errors: the built tmbs (and the menu and readers in-process) on bad, absurd, huge,
# non-finite and odd input (headers, numbers, configuration files, options, long runs,
# singular and unreachable poses) and inputs exactly on the boundary of what is accepted:
# what it writes, its messages, its exit status and its peak memory.
tmbs_add_subject_tests(SLOW servo_runs_test)
