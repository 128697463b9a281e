footlab_module(bounds DEPENDS footlab_support Eigen3::Eigen PkgConfig::IPOPT)
