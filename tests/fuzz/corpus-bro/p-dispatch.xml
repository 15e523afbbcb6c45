<?xml version="1.0" encoding="UTF-8"?>
<dispatchDataResponse xmlns="http://www.broservices.nl/xsd/dsbhr/2.0" xmlns:bhrcommon="http://www.broservices.nl/xsd/bhrcommon/2.0" xmlns:brocom="http://www.broservices.nl/xsd/brocommon/3.0" xmlns:gml="http://www.opengis.net/gml/3.2">
<dispatchDocument><BHR_O gml:id="BRO_6">
<brocom:broId>BHR000000000301</brocom:broId>
<standardizedLocation><brocom:location srsName="urn:ogc:def:crs:EPSG::4258" gml:id="a"><gml:pos>52.058 5.015</gml:pos></brocom:location></standardizedLocation>
<deliveredLocation><bhrcommon:location srsName="urn:ogc:def:crs:EPSG::28992" gml:id="b"><gml:pos>129491.0 452255.0</gml:pos></bhrcommon:location></deliveredLocation>
<deliveredVerticalPosition><bhrcommon:offset uom="m">0.21</bhrcommon:offset><bhrcommon:verticalDatum>NAP</bhrcommon:verticalDatum></deliveredVerticalPosition>
<boreholeSampleDescription gml:id="c"><bhrcommon:result>
<bhrcommon:soilLayer><bhrcommon:upperBoundary uom="m">0.000</bhrcommon:upperBoundary><bhrcommon:lowerBoundary uom="m">0.600</bhrcommon:lowerBoundary><bhrcommon:layerComponent><bhrcommon:horizonCode>Aa</bhrcommon:horizonCode><bhrcommon:soilType><bhrcommon:standardSoilName>sterkSiltigeKlei</bhrcommon:standardSoilName></bhrcommon:soilType></bhrcommon:layerComponent></bhrcommon:soilLayer>
<bhrcommon:soilLayer><bhrcommon:upperBoundary uom="m">0.600</bhrcommon:upperBoundary><bhrcommon:lowerBoundary uom="m">1.500</bhrcommon:lowerBoundary></bhrcommon:soilLayer>
</bhrcommon:result></boreholeSampleDescription>
</BHR_O></dispatchDocument>
</dispatchDataResponse>
