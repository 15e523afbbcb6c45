# io/gml: SBRT-GML (OGC CIS 1.1 + the Strata ADE schema in schema/): streaming writer and
# reader over libxml2 (the hardened input in io/common: io_xml), offline XML Schema
# validation.
strata_add_layer(io_gml
  SOURCES
    GmlWriter.cpp GmlWriteCommon.cpp GmlWriteModel.cpp GmlWriteStandard.cpp GmlWriteCompact.cpp
    GmlReader.cpp GmlReadCoverage.cpp GmlReadPartitions.cpp GmlReadModel.cpp GmlAssemble.cpp
    GmlReadThesis.cpp GmlSchemaFind.cpp GmlValidate.cpp GmlCrs.cpp NumberText.cpp XmlOut.cpp
  PUBLIC_DEPS strata::core
  PRIVATE_DEPS strata::io_xml LibXml2::LibXml2 strata::srs)
# The default place of schema/ (and of ../shared/ogc-schemas) for findGmlSchemas.
target_compile_definitions(strata_io_gml PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
