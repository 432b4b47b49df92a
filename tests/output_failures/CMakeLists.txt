# Output that fails: a full disk, a broken pipe, closed standard streams and writes failing
# part-way, for every command and the menu: the status, the message, and no row claimed that
# was not written.
tmbs_add_subject_tests(SLOW lost_output_test write_failure_test)
