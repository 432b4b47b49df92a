# The menu: whole sessions, the golden transcripts' numbers against the core, option 5's line
# on the assembly modes, the Fortran formats and the list-directed reader, the menu against
# the batch commands, and its answers from a file or a pipe through the executable.
tmbs_add_subject_tests()
