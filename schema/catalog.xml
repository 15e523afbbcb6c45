<?xml version="1.0" encoding="UTF-8"?>
<!-- OASIS XML catalog for the SBRT-GML ADE schema: maps its published URL onto the file beside
     this catalog (relative paths resolve against this file). Use it together with the OGC
     catalog in shared/ogc-schemas, e.g.
       XML_CATALOG_FILES="../shared/ogc-schemas/catalog.xml schema/catalog.xml" \
         xmllint -nonet -noout -schema http://strata.example.org/sbrt/1.0/sbrt.xsd model.gml -->
<catalog xmlns="urn:oasis:names:tc:entity:xmlns:xml:catalog" prefer="public">
  <system systemId="http://strata.example.org/sbrt/1.0/sbrt.xsd" uri="sbrt-1.0.xsd"/>
  <uri name="http://strata.example.org/sbrt/1.0/sbrt.xsd" uri="sbrt-1.0.xsd"/>
</catalog>
