# The report program run by `maic report` (Python 3 with matplotlib and h5py). Nothing to build:
# a build-tree maic runs it from this source directory, an installed one from here.
install(FILES maic_report.py DESTINATION ${MAIC_INSTALL_REPORT_DIR}
        PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ
                    WORLD_EXECUTE)
install(DIRECTORY maicreport DESTINATION ${MAIC_INSTALL_REPORT_DIR}
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
