# walkmechConfig.cmake as `make install` writes it (cmake --install generates its own from
# walkmechConfig.cmake.in): find_package(walkmech) gives the INTERFACE target walkmech::walkmech.
include("${CMAKE_CURRENT_LIST_DIR}/walkmechTargets.cmake")
set(walkmech_FOUND TRUE)
