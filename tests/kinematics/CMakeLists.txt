# Kinematics: actuator lengths and their rates, S, S^-1 and D, statics, Euler angles and the
# geometry, against the report's tables, closed forms and finite differences; the batched
# paths against the scalar ones; the hot paths' allocations; the core's numerical edges
# (singular S and T, unreachable lengths, absurd input).
tmbs_add_subject_tests()
