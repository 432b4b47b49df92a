# The configuration file: TOML to a Platform, the limits it sets, and the depth of its keys.
tmbs_add_subject_tests()
