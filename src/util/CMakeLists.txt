strata_add_layer(util SOURCES AtomicFile.cpp CsvLine.cpp Text.cpp)
