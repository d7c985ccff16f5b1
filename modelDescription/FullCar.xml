<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FullCar" guid="{3c0a1e94-7b52-4f18-b6d3-95e2a47c0f6b}" description="Example vehicle for ride co-simulation: a mid-size passenger car as a linear seven degree-of-freedom ride model (body heave, pitch, roll; four unsprung masses on tyre springs) with the driver's seat load as input" version="0.1.0" generationTool="seatcomfort 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="FullCar" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="g" factor="0.10197162129779283"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="kN/m" factor="0.001"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings: a call succeeded with a remark"/>
    <Category name="logStatusDiscard" description="A step could not be completed and was rolled back; always reported"/>
    <Category name="logStatusError" description="A call was refused or failed; always reported"/>
    <Category name="logStatusFatal" description="The instance is unusable; always reported"/>
    <Category name="logCalls" description="Trace of every FMI function call with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="body.mass" valueReference="1" description="Sprung mass without the driver and the driver's seat (they load the body through the seat inputs)" causality="parameter" variability="fixed">
      <Real unit="kg" min="100" max="10000" start="1300"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitch_inertia" valueReference="2" description="Pitch moment of inertia of the sprung mass about its centre of gravity" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="10" max="50000" start="2340"/>
    </ScalarVariable>
    <ScalarVariable name="body.roll_inertia" valueReference="3" description="Roll moment of inertia of the sprung mass about its centre of gravity" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="10" max="20000" start="500"/>
    </ScalarVariable>
    <ScalarVariable name="body.cg_to_front_axle" valueReference="4" description="Distance of the centre of gravity behind the front axle (a)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.1" max="5" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="body.cg_to_rear_axle" valueReference="5" description="Distance of the centre of gravity ahead of the rear axle (b)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.1" max="5" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="front.track" valueReference="6" description="Front track width" causality="parameter" variability="fixed">
      <Real unit="m" min="0.5" max="3" start="1.55"/>
    </ScalarVariable>
    <ScalarVariable name="rear.track" valueReference="7" description="Rear track width" causality="parameter" variability="fixed">
      <Real unit="m" min="0.5" max="3" start="1.55"/>
    </ScalarVariable>
    <ScalarVariable name="front.unsprung_mass" valueReference="8" description="Unsprung mass of one front wheel" causality="parameter" variability="fixed">
      <Real unit="kg" min="1" max="500" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="rear.unsprung_mass" valueReference="9" description="Unsprung mass of one rear wheel" causality="parameter" variability="fixed">
      <Real unit="kg" min="1" max="500" start="35"/>
    </ScalarVariable>
    <ScalarVariable name="front.suspension.stiffness" valueReference="10" description="Wheel-rate stiffness of one front suspension (spring and bushings at the wheel)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1000" max="1000000" start="23000"/>
    </ScalarVariable>
    <ScalarVariable name="rear.suspension.stiffness" valueReference="11" description="Wheel-rate stiffness of one rear suspension" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1000" max="1000000" start="23000"/>
    </ScalarVariable>
    <ScalarVariable name="front.suspension.damping" valueReference="12" description="Linear damping of one front suspension at the wheel" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0" max="100000" start="1450"/>
    </ScalarVariable>
    <ScalarVariable name="rear.suspension.damping" valueReference="13" description="Linear damping of one rear suspension at the wheel" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0" max="100000" start="1300"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.stiffness" valueReference="14" description="Radial stiffness of one tyre (point contact; tyre damping neglected as small)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="10000" max="10000000" start="200000"/>
    </ScalarVariable>
    <ScalarVariable name="seat.position_x" valueReference="15" description="Driver's seat reference point ahead of the centre of gravity" causality="parameter" variability="fixed">
      <Real unit="m" min="-5" max="5" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="seat.position_y" valueReference="16" description="Driver's seat reference point left of the centre line (left-hand drive)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1.5" max="1.5" start="0.37"/>
    </ScalarVariable>
    <ScalarVariable name="seat.position_z" valueReference="17" description="Height of the seat mount above the centre of gravity (negative: below); fore-aft floor motion is its lever on pitch" causality="parameter" variability="fixed">
      <Real unit="m" min="-2" max="2" start="-0.25"/>
    </ScalarVariable>
    <ScalarVariable name="seat.added_mass" valueReference="18" description="A rigid mass fixed to the body at the seat point: the occupant and seat when they are not simulated by HumanSeatVibration" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" max="500" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.max_step" valueReference="19" description="Largest internal Runge-Kutta step (smaller steps are taken for the wheel hop)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.00001" max="0.01" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="road.front_left.z" valueReference="100" description="Road height under the front left tyre (up positive)" causality="input" variability="continuous">
      <Real unit="m" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="road.front_right.z" valueReference="101" description="Road height under the front right tyre (up positive)" causality="input" variability="continuous">
      <Real unit="m" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="road.rear_left.z" valueReference="102" description="Road height under the rear left tyre (up positive)" causality="input" variability="continuous">
      <Real unit="m" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="road.rear_right.z" valueReference="103" description="Road height under the rear right tyre (up positive)" causality="input" variability="continuous">
      <Real unit="m" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seat.load.force_x" valueReference="104" description="Fore-aft force of the floor on seat and occupant, less its static value (HumanSeatVibration floor.load.force_x); the body carries the opposite" causality="input" variability="continuous">
      <Real unit="N" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seat.load.force_z" valueReference="105" description="Vertical force of the floor on seat and occupant, less their weight (HumanSeatVibration floor.load.force_z); the body carries the opposite" causality="input" variability="continuous">
      <Real unit="N" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seat.load.moment_y" valueReference="106" description="Pitch moment of the floor on seat and occupant about the seat reference point, less its static value (HumanSeatVibration floor.load.moment_y)" causality="input" variability="continuous">
      <Real unit="N.m" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seat.acc_z" valueReference="200" description="Vertical acceleration of the floor at the seat mount (to HumanSeatVibration floor.acc_z)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="seat.acc_x" valueReference="201" description="Fore-aft acceleration of the floor at the seat mount from body pitch (to HumanSeatVibration floor.acc_x)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="seat.pitch_acc" valueReference="202" description="Pitch acceleration of the body, nose down positive (to HumanSeatVibration floor.pitch_acc)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.z" valueReference="203" description="Heave of the centre of gravity from the static equilibrium (up positive)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitch" valueReference="204" description="Pitch angle of the body from the static equilibrium (nose down positive)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="body.roll" valueReference="205" description="Roll angle of the body from the static equilibrium (left side up positive)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="body.acc_z" valueReference="206" description="Vertical acceleration of the centre of gravity" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="front_left.suspension.deflection" valueReference="207" description="Compression of the front left suspension from its static value" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="front_right.suspension.deflection" valueReference="208" description="Compression of the front right suspension from its static value" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rear_left.suspension.deflection" valueReference="209" description="Compression of the rear left suspension from its static value" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rear_right.suspension.deflection" valueReference="210" description="Compression of the rear right suspension from its static value" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="seat.effective_mass" valueReference="300" description="Mass a vertical force at the seat point meets on the free body, 1/(r' M^-1 r): the seat point's inertance above the body modes" causality="calculatedParameter" variability="tunable">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="front.wheel_hop_frequency" valueReference="301" description="Undamped natural frequency of a front wheel between suspension and tyre springs, sqrt((k + k_t)/m_u)/(2 pi)" causality="calculatedParameter" variability="tunable">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="rear.wheel_hop_frequency" valueReference="302" description="Undamped natural frequency of a rear wheel between suspension and tyre springs, sqrt((k + k_t)/m_u)/(2 pi)" causality="calculatedParameter" variability="tunable">
      <Real unit="Hz"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="27" dependencies="24 25 26"/>
      <Unknown index="28" dependencies="24 25 26"/>
      <Unknown index="29" dependencies="24 25 26"/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies="24 25 26"/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
