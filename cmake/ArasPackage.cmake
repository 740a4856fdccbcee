# The Debian package (CPack): every installed file, from the binaries to the units, the default
# configuration, the DDS profiles, the DBC and the maps, for the /usr prefix (configuration in
# /etc/aras, every file there a conffile), with the runtime dependencies dpkg-shlibdeps finds in
# the binaries and the maintainer scripts of deploy/debian (the system user, the units' preset).
#   cmake --build build --target package   ->  build/aras_VERSION_ARCH.deb
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME aras)
set(CPACK_PACKAGE_VENDOR "ARAS")
set(CPACK_PACKAGE_CONTACT "ARAS maintainers <aras@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Rider assistance for powered two-wheelers: curve warning and the ARAS bus")
set(CPACK_PACKAGE_DESCRIPTION
    "The curve warning of Biral, Da Lio, Lot and Sartori (2010) and the further ARAS functions as DDS nodes, with the CAN/DDS gateway, fusion, the digital road, the HMI manager and their systemd units.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_INSTALL_PREFIX /usr)
# Without their debug information (about 700 MB): the build tree keeps it.
set(CPACK_STRIP_FILES ON)
# The configuration goes to /etc/aras, outside the prefix: installed with DESTDIR, not by
# relocating the prefix into CPack's staging directory.
set(CPACK_SET_DESTDIR ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The maintainer scripts: systemd-sysusers or useradd (passwd, essential) make the user.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS systemd)
# aras-eval's figures (share/aras/aras_eval_plot.py).
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "python3-matplotlib, python3-numpy")

# Every file under /etc/aras is the administrator's once installed (dpkg keeps their edits).
file(GLOB_RECURSE config_files RELATIVE ${CMAKE_SOURCE_DIR}/config CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/config/*)
set(conffiles "")
foreach(file IN LISTS config_files)
  string(APPEND conffiles "/etc/aras/${file}\n")
endforeach()
string(APPEND conffiles "/etc/aras/dds/aras_topics.xml\n")
file(WRITE ${CMAKE_BINARY_DIR}/debian/conffiles "${conffiles}")
foreach(script postinst prerm postrm)
  configure_file(${CMAKE_SOURCE_DIR}/deploy/debian/${script} ${CMAKE_BINARY_DIR}/debian/${script}
                 COPYONLY)
endforeach()
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${CMAKE_BINARY_DIR}/debian/conffiles ${CMAKE_BINARY_DIR}/debian/postinst
    ${CMAKE_BINARY_DIR}/debian/prerm ${CMAKE_BINARY_DIR}/debian/postrm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
install(FILES ${CMAKE_SOURCE_DIR}/deploy/debian/sysusers.conf DESTINATION lib/sysusers.d
        RENAME aras.conf)
include(CPack)
