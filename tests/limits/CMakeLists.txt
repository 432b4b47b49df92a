# Limits: the stroke, speed and force limits and a row's validity, in the core and as
# `tmbs trajectory` and `tmbs lengths` apply them at their boundaries.
tmbs_add_subject_tests()
