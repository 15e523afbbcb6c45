<?xml version="1.0"?>
<x:registrationRequest xmlns:x="http://www.broservices.nl/xsd/isbhr-gt/2.1" xmlns:y="http://www.broservices.nl/xsd/bhrgtcommon/2.1" xmlns:b="http://www.broservices.nl/xsd/brocommon/3.0" xmlns:g="http://www.opengis.net/gml/3.2">
<b:requestReference>HB001</b:requestReference>
<x:sourceDocument><x:BHR_GT_CompleteReport_V1 g:id="id_1">
<x:boreholeSampleDescription><y:descriptiveBoreholeLog>
<y:layer><y:upperBoundary uom="m">0.00</y:upperBoundary><y:lowerBoundary uom="m">0.40</y:lowerBoundary><y:soil><y:geotechnicalSoilName>klei</y:geotechnicalSoilName></y:soil></y:layer>
<y:layer><y:upperBoundary uom="m">0.40</y:upperBoundary><y:lowerBoundary uom="m">2.20</y:lowerBoundary><y:soil><y:geotechnicalSoilName>zand</y:geotechnicalSoilName></y:soil></y:layer>
</y:descriptiveBoreholeLog></x:boreholeSampleDescription>
<x:objectIdAccountableParty>HB001</x:objectIdAccountableParty>
<x:deliveredLocation><y:location><g:Point srsName="urn:ogc:def:crs:EPSG::28992" g:id="p"><g:pos>182243.9 335073.8</g:pos></g:Point></y:location></x:deliveredLocation>
<x:deliveredVerticalPosition><y:offset uom="m">37.74</y:offset><y:verticalDatum>NAP</y:verticalDatum></x:deliveredVerticalPosition>
</x:BHR_GT_CompleteReport_V1></x:sourceDocument>
</x:registrationRequest>
