# walkmechTargets.cmake as `make install` writes it (cmake --install exports its own): the
# INTERFACE target walkmech::walkmech over the installed headers, C99, linked with libm.
get_filename_component(_walkmech_prefix "${CMAKE_CURRENT_LIST_DIR}/../../.." ABSOLUTE)
if(NOT TARGET walkmech::walkmech)
    add_library(walkmech::walkmech INTERFACE IMPORTED)
    set_target_properties(walkmech::walkmech PROPERTIES
        INTERFACE_COMPILE_FEATURES "c_std_99"
        INTERFACE_INCLUDE_DIRECTORIES "${_walkmech_prefix}/include/walkmech")
    if(UNIX)
        set_property(TARGET walkmech::walkmech PROPERTY INTERFACE_LINK_LIBRARIES m)
    endif()
endif()
unset(_walkmech_prefix)
