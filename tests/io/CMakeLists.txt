# Tables in and out: the CSV reader, the table writer, the shortest number text and the
# number syntax of option values and cells.
tmbs_add_subject_tests()
