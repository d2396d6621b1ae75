# Where `cmake --install` and the Debian package put accelnav's files (GNUInstallDirs):
#   bin/accelnav, bin/accelnav-cli
#   share/applications/accelnav.desktop, share/icons/hicolor/<N>x<N>/apps/accelnav.png
#   share/accelnav/translations/accelnav_<lang>.qm, share/accelnav/demo/
#   share/man/man1/accelnav.1.gz, share/man/man1/accelnav-cli.1.gz
include(GNUInstallDirs)

set(ACCELNAV_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/accelnav")
set(ACCELNAV_INSTALL_TRANSLATIONSDIR "${ACCELNAV_INSTALL_DATADIR}/translations")
set(ACCELNAV_INSTALL_DEMODIR "${ACCELNAV_INSTALL_DATADIR}/demo")

# The console finds its installed translations relative to its own binary, so the tree
# works wherever it is installed (`cmake --install --prefix`, DESTDIR, the package's /usr).
file(RELATIVE_PATH ACCELNAV_TRANSLATIONS_FROM_BINDIR
    "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_PREFIX}/${ACCELNAV_INSTALL_TRANSLATIONSDIR}")
