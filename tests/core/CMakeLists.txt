hamilton_add_tests(core LIBS hamilton_core)
