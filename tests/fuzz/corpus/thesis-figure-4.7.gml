<?xml version="1.0" encoding="UTF-8"?>
<!-- Thesis figure 4.7 ("Use of GML for encoding a SBRT"), made well-formed: namespace
     declarations added for the SBRT, CIS and GML prefixes, "<sequenceRule Linear </sequenceRule>"
     written as an element, and the second partition ("...") filled in. A 2 x 1 support grid
     (Lat 0..2, Long 0..1) with two intervals in each stack. -->
<SBRT:StackBasedTerrain xmlns:SBRT="http://example.org/thesis/sbrt"
                        xmlns:CIS="http://www.opengis.net/cis/1.1/gml"
                        xmlns:GML="http://www.opengis.net/gml/3.2">
  <domainSet>
    <SBRT:RegularGrid dimension="2">
      <CIS:Axis axisLabel="Lat" lowerBound="0" upperBound="2" resolution="1"/>
      <CIS:Axis axisLabel="Long" lowerBound="0" upperBound="1" resolution="1"/>
    </SBRT:RegularGrid>
  </domainSet>
  <metadata>
    <CIS:Extension materialSet="ground 0, water 1, undefined u"/>
  </metadata>

  <CIS:Partition>
    <CIS:EnvelopeByAxis>
      <CIS:axisExtent axisLabel="Lat" lowerBound="0" upperBound="1"/>
      <CIS:axisExtent axisLabel="Long" lowerBound="0" upperBound="1"/>
    </CIS:EnvelopeByAxis>

    <coverage>
      <domainSet>
        <SBRT:IrregularGrid dimension="1">
          <CIS:DistortedAxis>
            <CIS:Axis axisLabel="Height" lowerBound="0" upperBound="5"/>
            <CIS:Displacement directPosition="0, 2.5"/>
          </CIS:DistortedAxis>
        </SBRT:IrregularGrid>
      </domainSet>
      <materialSet> 0 1 </materialSet>
      <GML:CoverageFunction>
        <sequenceRule>Linear</sequenceRule>
        <startPoint> 0 </startPoint>
      </GML:CoverageFunction>
    </coverage>
  </CIS:Partition>

  <CIS:Partition>
    <CIS:EnvelopeByAxis>
      <CIS:axisExtent axisLabel="Lat" lowerBound="1" upperBound="2"/>
      <CIS:axisExtent axisLabel="Long" lowerBound="0" upperBound="1"/>
    </CIS:EnvelopeByAxis>

    <coverage>
      <domainSet>
        <SBRT:IrregularGrid dimension="1">
          <CIS:DistortedAxis>
            <CIS:Axis axisLabel="Height" lowerBound="0" upperBound="4"/>
            <CIS:Displacement directPosition="1, 3"/>
          </CIS:DistortedAxis>
        </SBRT:IrregularGrid>
      </domainSet>
      <materialSet> 1 0 </materialSet>
      <GML:CoverageFunction>
        <sequenceRule>Linear</sequenceRule>
        <startPoint> 0 </startPoint>
      </GML:CoverageFunction>
    </coverage>
  </CIS:Partition>
</SBRT:StackBasedTerrain>
