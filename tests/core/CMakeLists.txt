hamilton_add_tests(core LIBS hamilton_core nlohmann_json::nlohmann_json ZLIB::ZLIB)
