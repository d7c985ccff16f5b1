<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Road" guid="{9d4b7f20-58c3-4a6e-8e1d-c2f6035ab871}" description="ISO 8608 random road (classes A-H) under the four wheels of a car at constant speed: two independent tracks, the rear wheels a wheelbase behind the front" version="0.1.0" generationTool="seatcomfort 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Road" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="RoadClass" description="ISO 8608 road class (displacement PSD at 0.1 cycles/m, geometric mean of the class)">
      <Enumeration>
        <Item name="A" value="1" description="Very good: Gd(n0) = 16e-6 m3"/>
        <Item name="B" value="2" description="Good: Gd(n0) = 64e-6 m3"/>
        <Item name="C" value="3" description="Average: Gd(n0) = 256e-6 m3"/>
        <Item name="D" value="4" description="Poor: Gd(n0) = 1024e-6 m3"/>
        <Item name="E" value="5" description="Very poor: Gd(n0) = 4096e-6 m3"/>
        <Item name="F" value="6" description="Gd(n0) = 16384e-6 m3"/>
        <Item name="G" value="7" description="Gd(n0) = 65536e-6 m3"/>
        <Item name="H" value="8" description="Gd(n0) = 262144e-6 m3"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings: a call succeeded with a remark"/>
    <Category name="logStatusDiscard" description="A step could not be completed and was rolled back; always reported"/>
    <Category name="logStatusError" description="A call was refused or failed; always reported"/>
    <Category name="logStatusFatal" description="The instance is unusable; always reported"/>
    <Category name="logCalls" description="Trace of every FMI function call with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="road.class" valueReference="1" description="ISO 8608 class of the road" causality="parameter" variability="fixed">
      <Enumeration declaredType="RoadClass" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="road.seed" valueReference="2" description="Seed of the random phases: the same seed gives the same road; the right track uses the next seed" causality="parameter" variability="fixed">
      <Integer min="0" max="2147483646" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.speed" valueReference="3" description="Constant driving speed" causality="parameter" variability="fixed">
      <Real unit="m/s" min="0.5" max="70" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.wheelbase" valueReference="4" description="Distance between the axles: the rear wheels see the front wheels' road this much later" causality="parameter" variability="fixed">
      <Real unit="m" min="0.5" max="10" start="2.7"/>
    </ScalarVariable>
    <ScalarVariable name="road.fade_in" valueReference="5" description="Distance over which the road rises from flat to its full roughness (half a cosine)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.1" max="1000" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="road.front_left.z" valueReference="200" description="Road height under the front left tyre (up positive)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.front_right.z" valueReference="201" description="Road height under the front right tyre (up positive)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.rear_left.z" valueReference="202" description="Road height under the rear left tyre (up positive)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.rear_right.z" valueReference="203" description="Road height under the rear right tyre (up positive)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.distance" valueReference="204" description="Distance the front axle has travelled from the start" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
