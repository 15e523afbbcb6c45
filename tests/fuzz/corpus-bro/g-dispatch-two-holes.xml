<?xml version="1.0" encoding="UTF-8"?>
<dispatchDataResponse xmlns="http://www.broservices.nl/xsd/dsbhrg/3.1" xmlns:bhrgcom="http://www.broservices.nl/xsd/bhrgcommon/3.1" xmlns:brocom="http://www.broservices.nl/xsd/brocommon/3.0" xmlns:gml="http://www.opengis.net/gml/3.2">
<dispatchDocument><BHR_G_O gml:id="BRO_1">
<brocom:broId>BHR000000000201</brocom:broId>
<deliveredLocation><bhrgcom:location><gml:Point srsName="urn:ogc:def:crs:EPSG::28992" gml:id="a"><gml:pos>198115.0 317197.0</gml:pos></gml:Point></bhrgcom:location></deliveredLocation>
<deliveredVerticalPosition><bhrgcom:offset uom="m">173.5</bhrgcom:offset><bhrgcom:verticalDatum>NAP</bhrgcom:verticalDatum></deliveredVerticalPosition>
<boreholeSampleDescription><bhrgcom:BoreholeSampleDescription gml:id="b"><bhrgcom:descriptiveBoreholeLog><bhrgcom:DescriptiveBoreholeLog gml:id="c">
<bhrgcom:layer><bhrgcom:Layer gml:id="d"><bhrgcom:upperBoundary uom="m">0.0</bhrgcom:upperBoundary><bhrgcom:lowerBoundary uom="m">4.0</bhrgcom:lowerBoundary><bhrgcom:soil><bhrgcom:soilNameNEN5104>leemNietGespecificeerd</bhrgcom:soilNameNEN5104></bhrgcom:soil></bhrgcom:Layer></bhrgcom:layer>
</bhrgcom:DescriptiveBoreholeLog></bhrgcom:descriptiveBoreholeLog></bhrgcom:BoreholeSampleDescription></boreholeSampleDescription>
</BHR_G_O></dispatchDocument>
<dispatchDocument><BHR_G_O gml:id="BRO_2">
<brocom:broId>BHR000000000202</brocom:broId>
<standardizedLocation><brocom:location srsName="urn:ogc:def:crs:EPSG::4258" gml:id="e"><gml:pos>50.84 5.99</gml:pos></brocom:location></standardizedLocation>
<deliveredVerticalPosition><bhrgcom:offset uom="m">170.0</bhrgcom:offset><bhrgcom:verticalDatum>LAT</bhrgcom:verticalDatum></deliveredVerticalPosition>
</BHR_G_O></dispatchDocument>
</dispatchDataResponse>
