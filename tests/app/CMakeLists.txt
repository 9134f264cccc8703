hamilton_add_tests(app LIBS hamilton_core)
