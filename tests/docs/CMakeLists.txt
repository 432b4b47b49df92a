# The documents held to what they show: every example of README.md and docs/*.md, and every row
# of the table of docs/input-errors.md, run through the shell with the built executable
# (documents_test.cpp).
tmbs_add_subject_tests()
