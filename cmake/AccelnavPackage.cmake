# The Debian package: `cpack -G DEB` in a build directory (the release preset's, for an
# optimised build) writes accelnav_<version>_amd64.deb of everything `cmake --install`
# puts in place. Its dependencies are the Debian packages of the libraries the binaries
# link, found by dpkg-shlibdeps (dpkg-dev), so they follow whatever Qt the build used.
set(CPACK_PACKAGE_NAME accelnav)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "the accelnav developers")
set(CPACK_PACKAGE_CONTACT "the accelnav developers <maintainers@users.noreply.accelnav.example>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
string(CONCAT CPACK_PACKAGE_DESCRIPTION
    "accelnav turns the accelerations of a hand-held pointer with a 3-axis MEMS\n"
    "accelerometer into the trajectory and length of each stroke, with its\n"
    "uncertainty. The package holds the Qt console (accelnav: live plots, the\n"
    "calibration wizard, session review, experiment report), the command line\n"
    "accelnav-cli (process, calibrate, simulate, record, live, report), their\n"
    "manual pages, the English and Spanish interface and a demo session.")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_STRIP_FILES ON)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)   # accelnav_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Not linked, so shlibdeps cannot see them: Qt's own Spanish strings (dialog buttons, the
# wizard's Back/Next) and the font of the experiment report's PDF.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-translations-l10n, fonts-dejavu-core")

# The licence where Debian keeps each package's (share/doc/<package>/copyright).
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR} RENAME copyright)

include(CPack)
