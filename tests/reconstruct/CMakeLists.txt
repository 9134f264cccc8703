hamilton_add_tests(reconstruct LIBS hamilton_reconstruct hamilton_synthetic
                                nlohmann_json::nlohmann_json)
