footlab_module(geometry DEPENDS footlab_support CGAL::CGAL PkgConfig::GMP PkgConfig::MPFR)
if(FOOTLAB_SANITIZE)
  # CGAL's arrangements downcast in-place DCEL base objects, which UBSan's vptr check reports
  # inside CGAL's headers; every other UBSan and ASan check stays on for this module.
  target_compile_options(footlab_geometry PRIVATE -fno-sanitize=vptr)
endif()
