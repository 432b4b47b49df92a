# Workspace: excursions, speeds, pure wrenches, volumes, path intervals and slices against
# independent references and closed forms, and `tmbs workspace` and `tmbs draw`.
tmbs_add_subject_tests()
