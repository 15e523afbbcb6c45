strata_add_layer(util SOURCES AtomicFile.cpp CsvReader.cpp Text.cpp)
