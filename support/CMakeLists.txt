footlab_module(support DEPENDS nlohmann_json::nlohmann_json yaml-cpp::yaml-cpp PkgConfig::GMP PkgConfig::CAIRO Threads::Threads)
