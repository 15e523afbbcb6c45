<?xml version="1.0" encoding="UTF-8"?>
<dispatchDataResponse xmlns="http://www.broservices.nl/xsd/dsbhr-gt/2.1" xmlns:bhrgtcom="http://www.broservices.nl/xsd/bhrgtcommon/2.1" xmlns:brocom="http://www.broservices.nl/xsd/brocommon/3.0" xmlns:gml="http://www.opengis.net/gml/3.2">
<brocom:requestReference>-</brocom:requestReference>
<dispatchDocument>
<BHR_GT_O gml:id="BRO_1">
<brocom:broId>BHR000000000101</brocom:broId>
<deliveredLocation><bhrgtcom:location><gml:Point srsName="urn:ogc:def:crs:EPSG::28992" gml:id="p1"><gml:pos>155000.5 463000.25</gml:pos></gml:Point></bhrgtcom:location></deliveredLocation>
<deliveredVerticalPosition><bhrgtcom:offset uom="m">1.25</bhrgtcom:offset><bhrgtcom:verticalDatum>NAP</bhrgtcom:verticalDatum></deliveredVerticalPosition>
<standardizedLocation><brocom:location srsName="urn:ogc:def:crs:EPSG::4258" gml:id="p2"><gml:pos>52.1 5.3</gml:pos></brocom:location></standardizedLocation>
<boreholeSampleDescription><bhrgtcom:descriptiveBoreholeLog>
<bhrgtcom:layer><bhrgtcom:upperBoundary uom="m">0.00</bhrgtcom:upperBoundary><bhrgtcom:lowerBoundary uom="m">1.20</bhrgtcom:lowerBoundary><bhrgtcom:soil><bhrgtcom:geotechnicalSoilName>zwakZandigSilt</bhrgtcom:geotechnicalSoilName></bhrgtcom:soil></bhrgtcom:layer>
<bhrgtcom:layer><bhrgtcom:upperBoundary uom="m">1.20</bhrgtcom:upperBoundary><bhrgtcom:lowerBoundary uom="m">0.50</bhrgtcom:lowerBoundary></bhrgtcom:layer>
</bhrgtcom:descriptiveBoreholeLog></boreholeSampleDescription>
</BHR_GT_O>
</dispatchDocument>
</dispatchDataResponse>
