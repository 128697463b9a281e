# One GoogleTest binary per module folder, mirroring the source layout.
footlab_test_suite(support DEPENDS footlab_support)
footlab_test_suite(experiments DEPENDS footlab_experiments PkgConfig::LIBXML2)
footlab_test_suite(bounds DEPENDS footlab_bounds)
