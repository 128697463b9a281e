footlab_module(geometry DEPENDS footlab_support CGAL::CGAL PkgConfig::GMP PkgConfig::MPFR)
