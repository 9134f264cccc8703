hamilton_add_tests(e2e LIBS hamilton_synthetic hamilton_calib hamilton_reconstruct hamilton_solve
                       hamilton_session_subject)
