<?xml version="1.0" encoding="UTF-8"?>
<cis:GeneralGridCoverage xmlns:cis="http://www.opengis.net/cis/1.1/gml" xmlns:gml="http://www.opengis.net/gml/3.2" xmlns:swe="http://www.opengis.net/swe/2.0" xmlns:xlink="http://www.w3.org/1999/xlink" xmlns:sbrt="http://strata.example.org/sbrt/1.0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:schemaLocation="http://www.opengis.net/cis/1.1/gml http://schemas.opengis.net/cis/1.1/gml/cisAll.xsd http://strata.example.org/sbrt/1.0 http://strata.example.org/sbrt/1.0/sbrt.xsd" gml:id="sbrt">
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
        <cis:AxisExtent axisLabel="X" uomLabel="m" lowerBound="155000" upperBound="155100"/>
        <cis:AxisExtent axisLabel="Y" uomLabel="m" lowerBound="463000" upperBound="463100"/>
        <cis:AxisExtent axisLabel="H" uomLabel="m" lowerBound="-50" upperBound="-19"/>
      </cis:Envelope>
      <cis:GeneralGridCoverage gml:id="s0_0">
        <cis:CoverageFunction>
          <gml:GridFunction>
            <gml:sequenceRule axisOrder="+3 +1 +2">Linear</gml:sequenceRule>
            <gml:startPoint>0 0 0</gml:startPoint>
          </gml:GridFunction>
        </cis:CoverageFunction>
        <cis:DomainSet>
          <cis:GeneralGrid srsName="http://www.opengis.net/def/crs/EPSG/0/7415" axisLabels="X Y H">
            <cis:RegularAxis axisLabel="X" uomLabel="m" lowerBound="155050" upperBound="155050" resolution="100"/>
            <cis:RegularAxis axisLabel="Y" uomLabel="m" lowerBound="463050" upperBound="463050" resolution="100"/>
            <cis:IrregularAxis axisLabel="H" uomLabel="m">
              <cis:C>-37.5</cis:C>
              <cis:C>-19</cis:C>
            </cis:IrregularAxis>
            <cis:GridLimits srsName="http://www.opengis.net/def/crs/OGC/0/Index3D" axisLabels="i j k">
              <cis:IndexAxis axisLabel="i" lowerBound="0" upperBound="0"/>
              <cis:IndexAxis axisLabel="j" lowerBound="0" upperBound="0"/>
              <cis:IndexAxis axisLabel="k" lowerBound="0" upperBound="1"/>
            </cis:GridLimits>
          </cis:GeneralGrid>
        </cis:DomainSet>
        <cis:RangeSet>
          <cis:DataBlock>
            <cis:V>1</cis:V>
            <cis:V>2</cis:V>
          </cis:DataBlock>
        </cis:RangeSet>
        <cis:RangeType>
          <cis:FileReference>#range</cis:FileReference>
        </cis:RangeType>
      </cis:GeneralGridCoverage>
    </cis:Partition>
    <cis:Partition>
      <cis:Envelope srsName="http://www.opengis.net/def/crs/EPSG/0/7415" axisLabels="X Y H" srsDimension="3">
        <cis:AxisExtent axisLabel="X" uomLabel="m" lowerBound="155100" upperBound="155200"/>
        <cis:AxisExtent axisLabel="Y" uomLabel="m" lowerBound="463000" upperBound="463100"/>
        <cis:AxisExtent axisLabel="H" uomLabel="m" lowerBound="-50" upperBound="-19.5"/>
      </cis:Envelope>
      <cis:GeneralGridCoverage gml:id="s1_0">
        <cis:CoverageFunction>
          <gml:GridFunction>
            <gml:sequenceRule axisOrder="+3 +1 +2">Linear</gml:sequenceRule>
            <gml:startPoint>1 0 0</gml:startPoint>
          </gml:GridFunction>
        </cis:CoverageFunction>
        <cis:DomainSet>
          <cis:GeneralGrid srsName="http://www.opengis.net/def/crs/EPSG/0/7415" axisLabels="X Y H">
            <cis:RegularAxis axisLabel="X" uomLabel="m" lowerBound="155150" upperBound="155150" resolution="100"/>
            <cis:RegularAxis axisLabel="Y" uomLabel="m" lowerBound="463050" upperBound="463050" resolution="100"/>
            <cis:IrregularAxis axisLabel="H" uomLabel="m">
              <cis:C>-19.5</cis:C>
            </cis:IrregularAxis>
            <cis:GridLimits srsName="http://www.opengis.net/def/crs/OGC/0/Index3D" axisLabels="i j k">
              <cis:IndexAxis axisLabel="i" lowerBound="1" upperBound="1"/>
              <cis:IndexAxis axisLabel="j" lowerBound="0" upperBound="0"/>
              <cis:IndexAxis axisLabel="k" lowerBound="0" upperBound="0"/>
            </cis:GridLimits>
          </cis:GeneralGrid>
        </cis:DomainSet>
        <cis:RangeSet>
          <cis:DataBlock>
            <cis:V>2</cis:V>
          </cis:DataBlock>
        </cis:RangeSet>
        <cis:RangeType>
          <cis:FileReference>#range</cis:FileReference>
        </cis:RangeType>
      </cis:GeneralGridCoverage>
    </cis:Partition>
    <cis:Partition>
      <cis:Envelope srsName="http://www.opengis.net/def/crs/EPSG/0/7415" axisLabels="X Y H" srsDimension="3">
        <cis:AxisExtent axisLabel="X" uomLabel="m" lowerBound="155100" upperBound="155200"/>
        <cis:AxisExtent axisLabel="Y" uomLabel="m" lowerBound="463100" upperBound="463200"/>
        <cis:AxisExtent axisLabel="H" uomLabel="m" lowerBound="-50" upperBound="-20.5"/>
      </cis:Envelope>
      <cis:GeneralGridCoverage gml:id="s1_1">
        <cis:CoverageFunction>
          <gml:GridFunction>
            <gml:sequenceRule axisOrder="+3 +1 +2">Linear</gml:sequenceRule>
            <gml:startPoint>1 1 0</gml:startPoint>
          </gml:GridFunction>
        </cis:CoverageFunction>
        <cis:DomainSet>
          <cis:GeneralGrid srsName="http://www.opengis.net/def/crs/EPSG/0/7415" axisLabels="X Y H">
            <cis:RegularAxis axisLabel="X" uomLabel="m" lowerBound="155150" upperBound="155150" resolution="100"/>
            <cis:RegularAxis axisLabel="Y" uomLabel="m" lowerBound="463150" upperBound="463150" resolution="100"/>
            <cis:IrregularAxis axisLabel="H" uomLabel="m">
              <cis:C>-46.75</cis:C>
              <cis:C>-30</cis:C>
              <cis:C>-20.5</cis:C>
            </cis:IrregularAxis>
            <cis:GridLimits srsName="http://www.opengis.net/def/crs/OGC/0/Index3D" axisLabels="i j k">
              <cis:IndexAxis axisLabel="i" lowerBound="1" upperBound="1"/>
              <cis:IndexAxis axisLabel="j" lowerBound="1" upperBound="1"/>
              <cis:IndexAxis axisLabel="k" lowerBound="0" upperBound="2"/>
            </cis:GridLimits>
          </cis:GeneralGrid>
        </cis:DomainSet>
        <cis:RangeSet>
          <cis:DataBlock>
            <cis:V>1</cis:V>
            <cis:V>2</cis:V>
            <cis:V>1</cis:V>
          </cis:DataBlock>
        </cis:RangeSet>
        <cis:RangeType>
          <cis:FileReference>#range</cis:FileReference>
        </cis:RangeType>
      </cis:GeneralGridCoverage>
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
  <cis:Metadata>
    <sbrt:StackModel gml:id="model" zBase="-50" intervals="7">
      <sbrt:Grid srs="EPSG:7415" x0="155000" y0="463000" dx="100" dy="100" nx="2" ny="2"/>
      <sbrt:MaterialTable gml:id="materials">
        <sbrt:Material gml:id="material-1" id="1" name="clay" code="2" colour="#009200"/>
        <sbrt:Material gml:id="material-2" id="2" name="fine sand" code="5"/>
      </sbrt:MaterialTable>
    </sbrt:StackModel>
  </cis:Metadata>
</cis:GeneralGridCoverage>
