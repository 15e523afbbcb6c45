# io/borehole: borehole logs (CSV, AGS 4, AGS 3.1) into BoreholeSets, layer models (REGIS /
# nlmod NetCDF) straight into stacks, unit legend CSVs.
strata_add_layer(io_borehole
  SOURCES TextTable.cpp UnitLegend.cpp BoreholeCollector.cpp AgsGroups.cpp AgsRead.cpp
          BoreholeCsv.cpp BoreholeRead.cpp LayerModelGrid.cpp LayerModel.cpp Desurvey.cpp
          BoreholeFiles.cpp
  PUBLIC_DEPS strata::field
  PRIVATE_DEPS strata::io_common strata::srs)
