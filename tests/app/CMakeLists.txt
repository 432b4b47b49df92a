# The application layer: its checks' messages in each front end's words (app::Spelling).
tmbs_add_subject_tests()
