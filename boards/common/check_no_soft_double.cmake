# Post-build check: fails if an image links a double-precision routine of the
# run-time library (soft double: __aeabi_d*, __adddf3 and the like, and the
# conversions to and from double), for images that must not compute in
# double (they take coefficient sets designed at compile time).
#   cmake -DNM=<nm> -DELF=<image> [-DKEEP_ON_FAILURE=ON] -P check_no_soft_double.cmake
include(${CMAKE_CURRENT_LIST_DIR}/forbidden_symbols.cmake)
adrc_check_forbidden_symbols(check_no_soft_double
  "^(__aeabi_d[a-z0-9]*|__aeabi_[fil2u]*2d|__aeabi_l2d|__aeabi_ul2d|__aeabi_f2d|__[a-z]*df[0-9]|__[a-z]*df[a-z0-9]*|__extendsfdf2|__truncdfsf2)$"
  "links double arithmetic" "no double arithmetic")
