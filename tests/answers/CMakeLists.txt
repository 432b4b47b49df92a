# What the answers of the commands say they checked, and how they read what people give them:
# the limits a row was checked against (trajectory, lengths), angles in degrees and the units
# of a CSV header, the data sheet's force convention and payload, the mass of the D matrix,
# piped input, column names in any case and the completions. GoogleTest cases that run the
# built tmbs (tests/support/run_tmbs.hpp) and check the numbers it prints.
tmbs_add_subject_tests()
