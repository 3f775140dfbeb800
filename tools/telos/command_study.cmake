target_sources(telos PRIVATE ${CMAKE_CURRENT_LIST_DIR}/command_study.cpp)
# The report script `telos study` runs at the end (overridable with --report-script or
# $TELOS_STUDY_REPORT).
target_compile_definitions(telos PRIVATE
  TELOS_STUDY_REPORT_SCRIPT="${PROJECT_SOURCE_DIR}/tools/study_report.py")
# The build the report names (`telos study` records its binary and build type).
target_compile_definitions(telos PRIVATE TELOS_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
