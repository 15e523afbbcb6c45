strata_add_layer(field SOURCES Hyperfield.cpp BoreholeLog.cpp PUBLIC_DEPS strata::core)
