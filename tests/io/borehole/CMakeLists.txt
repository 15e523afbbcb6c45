# io/borehole tests: CSV, AGS 4, AGS 3.1 (committed test file in data/), BRO XML (documents the
# tests write), legend CSVs, layer models (synthetic NetCDF written with the C API), and the
# real files of ../shared/data/real.
set(STRATA_REAL_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data/real" CACHE PATH
    "Folder of the real test data sets (tests fail clearly when it is missing)")
strata_add_gtest(io_borehole_tests
  SOURCES Ags3ReadTest.cpp Ags4ReadTest.cpp AgsRealFileTest.cpp BoreholeCsvTest.cpp
          BoreholeCsvLayoutTest.cpp AgsRecordTest.cpp UnitLegendTest.cpp LayerModelTest.cpp
          BoreholeRepairTest.cpp AgsQuirksTest.cpp BoreholeFilesTest.cpp BroXmlTestDocs.cpp
          BroXmlReadTest.cpp BroXmlRealFileTest.cpp
  LIBS strata::io_borehole netCDF::netcdf)
target_compile_definitions(io_borehole_tests PRIVATE
  STRATA_BOREHOLE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  STRATA_REAL_DATA_DIR="${STRATA_REAL_DATA_DIR}")
