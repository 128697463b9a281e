footlab_module(automata DEPENDS footlab_support PkgConfig::Z3 PkgConfig::GMP)
