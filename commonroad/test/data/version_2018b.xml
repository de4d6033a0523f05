<?xml version="1.0" ?>
<commonRoad commonRoadVersion="2018b" benchmarkID="ZAM_Old-1_1_T-1" date="2018-01-01" author="a" affiliation="b" source="c" timeStepSize="0.1">
  <lanelet id="1"/>
</commonRoad>
