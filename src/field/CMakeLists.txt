strata_add_layer(field SOURCES Hyperfield.cpp PUBLIC_DEPS strata::core)
