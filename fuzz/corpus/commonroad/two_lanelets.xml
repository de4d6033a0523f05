<?xml version="1.0" ?>
<commonRoad commonRoadVersion="2020a" benchmarkID="ZAM_Fuzz-1_1_T-1" date="2020-01-01" author="a" affiliation="b" source="c" timeStepSize="0.1">
<lanelet id="1">
<leftBound><point><x>0</x><y>3.5</y></point><point><x>50</x><y>3.5</y></point></leftBound>
<rightBound><point><x>0</x><y>0</y></point><point><x>50</x><y>0</y></point></rightBound>
<successor ref="2"/><adjacentLeft ref="2" drivingDir="opposite"/>
<stopLine><lineMarking>solid</lineMarking><trafficLightRef ref="5"/></stopLine>
<laneletType>urban</laneletType><trafficSignRef ref="4"/>
</lanelet>
<lanelet id="2">
<leftBound><point><x>50</x><y>3.5</y></point><point><x>100</x><y>3.5</y></point></leftBound>
<rightBound><point><x>50</x><y>0</y></point><point><x>100</x><y>0</y></point></rightBound>
<predecessor ref="1"/>
<laneletType>urban</laneletType>
</lanelet>
<trafficSign id="4"><trafficSignElement><trafficSignID>274</trafficSignID><additionalValue>13.9</additionalValue></trafficSignElement></trafficSign>
<trafficLight id="5"><cycle><cycleElement><duration>30</duration><color>red</color></cycleElement><cycleElement><duration>30</duration><color>green</color></cycleElement><timeOffset>5</timeOffset></cycle></trafficLight>
<staticObstacle id="6"><type>parkedVehicle</type><shape><circle><radius>1</radius></circle></shape><initialState><position><point><x>40</x><y>1</y></point></position><orientation><exact>0</exact></orientation><time><exact>0</exact></time></initialState></staticObstacle>
<dynamicObstacle id="7">
<type>pedestrian</type><shape><polygon><point><x>-0.3</x><y>-0.3</y></point><point><x>0.3</x><y>-0.3</y></point><point><x>0</x><y>0.3</y></point></polygon></shape>
<initialState><position><point><x>10</x><y>1.75</y></point></position><orientation><exact>0</exact></orientation><time><exact>3</exact></time></initialState>
<trajectory><state><position><point><x>10.1</x><y>1.75</y></point></position><orientation><exact>0</exact></orientation><time><exact>4</exact></time></state></trajectory>
</dynamicObstacle>
<planningProblem id="9">
<initialState><position><point><x>2</x><y>1.75</y></point></position><orientation><exact>0</exact></orientation><time><exact>0</exact></time><velocity><exact>5</exact></velocity><yawRate><exact>0</exact></yawRate><slipAngle><exact>0</exact></slipAngle></initialState>
<goalState><position><rectangle><length>4</length><width>2</width><center><x>80</x><y>1.75</y></center></rectangle></position><time><intervalStart>10</intervalStart><intervalEnd>20</intervalEnd></time><velocity><intervalStart>0</intervalStart><intervalEnd>1</intervalEnd></velocity></goalState>
</planningProblem>
</commonRoad>
