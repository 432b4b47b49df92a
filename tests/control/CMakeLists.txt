# Control: the servo laws, their linearisation and poles, the valve law and sine envelopes,
# closed-loop runs (`tmbs servo`: steps, sweeps, saturation, tracking), hydraulics and relief.
tmbs_add_subject_tests(SLOW sweep_bandwidth_test)
