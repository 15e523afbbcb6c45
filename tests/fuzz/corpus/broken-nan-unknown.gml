<?xml version="1.0" encoding="UTF-8"?>
<sbrt:StackCoverage xmlns:cis="http://www.opengis.net/cis/1.1/gml" xmlns:gml="http://www.opengis.net/gml/3.2" xmlns:swe="http://www.opengis.net/swe/2.0" xmlns:xlink="http://www.w3.org/1999/xlink" xmlns:sbrt="http://strata.example.org/sbrt/1.0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:schemaLocation="http://www.opengis.net/cis/1.1/gml http://schemas.opengis.net/cis/1.1/gml/cisAll.xsd http://strata.example.org/sbrt/1.0 http://strata.example.org/sbrt/1.0/sbrt.xsd" gml:id="sbrt">
  <gml:description>Stack-based representation of terrain (SBRT): each cell of a regular 2D grid holds a stack of intervals (material, top); written by Strata.</gml:description>
  <cis:CoverageFunction>
    <gml:GridFunction>
      <gml:sequenceRule axisOrder="+3 +1 +2">Linear</gml:sequenceRule>
      <gml:startPoint>0 0 0</gml:startPoint>
    </gml:GridFunction>
  </cis:CoverageFunction>
  <cis:Envelope srsName="http://www.opengis.net/def/crs/EPSG/0/7415" axisLabels="X Y H" srsDimension="3">
    <cis:AxisExtent axisLabel="X" uomLabel="m" lowerBound="155000" upperBound="155200"/>
    <cis:AxisExtent axisLabel="Y" uomLabel="m" lowerBound="463000" upperBound="463200"/>
    <cis:AxisExtent axisLabel="H" uomLabel="m" lowerBound="-50" upperBound="-19"/>
  </cis:Envelope>
  <cis:PartitionSet>
    <cis:Partition>
      <cis:Envelope srsName="http://www.opengis.net/def/crs/EPSG/0/7415" axisLabels="X Y H" srsDimension="3">
        <cis:AxisExtent axisLabel="X" uomLabel="m" lowerBound="155000" upperBound="155200"/>
        <cis:AxisExtent axisLabel="Y" uomLabel="m" lowerBound="463000" upperBound="463200"/>
        <cis:AxisExtent axisLabel="H" uomLabel="m" lowerBound="-50" upperBound="-19"/>
      </cis:Envelope>
      <sbrt:StackTile gml:id="t0_0">
        <cis:CoverageFunction>
          <gml:GridFunction>
            <gml:sequenceRule axisOrder="+3 +1 +2">Linear</gml:sequenceRule>
            <gml:startPoint>0 0 0</gml:startPoint>
          </gml:GridFunction>
        </cis:CoverageFunction>
        <cis:DomainSet>
          <cis:GeneralGrid srsName="http://www.opengis.net/def/crs/EPSG/0/7415" axisLabels="X Y H">
            <cis:RegularAxis axisLabel="X" uomLabel="m" lowerBound="155050" upperBound="155150" resolution="100"/>
            <cis:RegularAxis axisLabel="Y" uomLabel="m" lowerBound="463050" upperBound="463150" resolution="100"/>
            <sbrt:StackAxis axisLabel="H" uomLabel="m" base="-50"/>
            <cis:GridLimits srsName="http://www.opengis.net/def/crs/OGC/0/Index3D" axisLabels="i j k">
              <cis:IndexAxis axisLabel="i" lowerBound="0" upperBound="1"/>
              <cis:IndexAxis axisLabel="j" lowerBound="0" upperBound="1"/>
              <cis:IndexAxis axisLabel="k" lowerBound="0" upperBound="2"/>
            </cis:GridLimits>
          </cis:GeneralGrid>
        </cis:DomainSet>
        <cis:RangeSet>
          <cis:FileReference>#t0_0s</cis:FileReference>
        </cis:RangeSet>
        <cis:RangeType>
          <cis:FileReference>#range</cis:FileReference>
        </cis:RangeType>
        <sbrt:Stacks xmlns="http://strata.example.org/sbrt/1.0" gml:id="t0_0s" fields="material top">
<s>1 12.5 2 31</s>
<s>9 NaN</s>
<s></s>
<s>1 3.25 2 20 1 29.5</s>
</sbrt:Stacks>
      </sbrt:StackTile>
    </cis:Partition>
  </cis:PartitionSet>
  <cis:RangeType>
    <swe:DataRecord id="range">
      <swe:field name="material">
        <swe:Category definition="http://strata.example.org/sbrt/1.0#material">
          <swe:label>material</swe:label>
          <swe:description>material of the interval: an id of the material table</swe:description>
          <swe:codeSpace xlink:href="#materials"/>
        </swe:Category>
      </swe:field>
    </swe:DataRecord>
  </cis:RangeType>
  <sbrt:StackModel gml:id="model" zBase="-50" intervals="6">
    <sbrt:Grid srs="EPSG:7415" x0="155000" y0="463000" dx="100" dy="100" nx="2" ny="2"/>
    <sbrt:MaterialTable gml:id="materials">
      <sbrt:Material gml:id="material-1" id="1" name="clay" code="2" colour="#009200"/>
      <sbrt:Material gml:id="material-2" id="2" name="fine sand" code="5"/>
    </sbrt:MaterialTable>
  </sbrt:StackModel>
</sbrt:StackCoverage>
