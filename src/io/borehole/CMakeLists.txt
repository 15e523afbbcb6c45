# io/borehole: borehole logs (CSV, AGS 4, AGS 3.1, BRO XML) into BoreholeSets, layer models
# (REGIS / nlmod NetCDF) straight into stacks, unit legend CSVs.
strata_add_layer(io_borehole
  SOURCES TextTable.cpp UnitLegend.cpp BoreholeCollector.cpp AgsGroups.cpp AgsRead.cpp
          BoreholeCsv.cpp BoreholeRead.cpp BroXmlDoc.cpp BroXmlRead.cpp LayerModelGrid.cpp
          LayerModel.cpp Desurvey.cpp BoreholeFiles.cpp
  PUBLIC_DEPS strata::field
  PRIVATE_DEPS strata::io_common strata::io_xml strata::srs)
