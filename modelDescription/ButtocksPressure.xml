<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ButtocksPressure" guid="{5b0c7a3e-2f41-4d8a-9c6e-7e1f0a9d4b52}" description="Finite-element buttocks (rigid bones, Mooney-Rivlin soft tissue, skin) on a foam cushion: seat pressure, contact area, interface shear, internal stress and the 16 x 16 pressure map, following the seat frame's vertical acceleration and the pelvis tilt" version="0.1.0" generationTool="seatcomfort 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ButtocksPressure" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
      <DisplayUnit name="cm2" factor="10000"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="g" factor="0.10197162129779283"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="kPa" factor="0.001"/>
      <DisplayUnit name="MPa" factor="0.000001"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="CushionMaterial" description="What the occupant sits on">
      <Enumeration>
        <Item name="rigid" value="1" description="Rigid flat surface (the thesis's E = 2 GPa cushion)"/>
        <Item name="thesis_soft" value="2" description="Flat foam block, the thesis's soft cushion E = 0.2 MPa (one-term Ogden-Storakers, alpha = 2)"/>
        <Item name="seat_foam" value="3" description="Flat foam block of a flexible PU seat foam with a buckling plateau (one-term Ogden-Storakers, alpha = 20)"/>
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
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="seat.cushion.material" valueReference="1" description="Cushion under the occupant" causality="parameter" variability="fixed">
      <Enumeration declaredType="CushionMaterial" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="seat.cushion.width" valueReference="2" description="Cushion width (lateral)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.3" max="0.8" start="0.48"/>
    </ScalarVariable>
    <ScalarVariable name="seat.cushion.depth" valueReference="3" description="Cushion depth (fore-aft) from its rear edge 240 mm behind the ischial tuberosities" causality="parameter" variability="fixed">
      <Real unit="m" min="0.3" max="0.8" start="0.55"/>
    </ScalarVariable>
    <ScalarVariable name="seat.cushion.thickness" valueReference="4" description="Cushion thickness (bottom held on a rigid support)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.02" max="0.2" start="0.06"/>
    </ScalarVariable>
    <ScalarVariable name="seat.cushion.wing_height" valueReference="23" description="Rise of the cushion's side wings above the pan, at the cushion's sides (0: flat; not for the rigid surface)" causality="parameter" variability="fixed">
      <Real unit="m" min="0" max="0.1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seat.cushion.wing_width" valueReference="24" description="Lateral extent of each wing, over which the top rises smoothly from the pan; under half the cushion width" causality="parameter" variability="fixed">
      <Real unit="m" min="0" max="0.2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seat.cushion.stiffness_factor" valueReference="5" description="Factor on the foam's moduli" causality="parameter" variability="fixed">
      <Real unit="1" min="0.1" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="seat.friction" valueReference="6" description="Coulomb friction coefficient between skin and seat" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="1" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="occupant.tissue.stiffness_factor" valueReference="7" description="Factor on the soft tissue's Mooney-Rivlin coefficients A1 = 1.65 kPa, A2 = 3.35 kPa (nu = 0.49 kept)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.05" max="20" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="occupant.skin.modulus" valueReference="8" description="Young's modulus of the skin membrane (2 mm, nu = 0.46)" causality="parameter" variability="fixed">
      <Real unit="Pa" min="10000" max="10000000" start="150000"/>
    </ScalarVariable>
    <ScalarVariable name="occupant.mass" valueReference="9" description="Body mass; 67.8 % of it loads the pelvis, 6.1 % each knee" causality="parameter" variability="fixed">
      <Real unit="kg" min="40" max="150" start="75"/>
    </ScalarVariable>
    <ScalarVariable name="occupant.tuberosity_spacing" valueReference="10" description="Distance between the ischial tuberosity centres" causality="parameter" variability="fixed">
      <Real unit="m" min="0.08" max="0.16" start="0.112"/>
    </ScalarVariable>
    <ScalarVariable name="occupant.hip_breadth" valueReference="11" description="Seated hip breadth" causality="parameter" variability="fixed">
      <Real unit="m" min="0.28" max="0.48" start="0.36"/>
    </ScalarVariable>
    <ScalarVariable name="occupant.thigh_thickness" valueReference="12" description="Thigh thickness (thigh clearance)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.11" max="0.22" start="0.16"/>
    </ScalarVariable>
    <ScalarVariable name="occupant.tissue_under_tuberosities" valueReference="13" description="Unloaded soft tissue between the ischial tuberosities and the skin" causality="parameter" variability="fixed">
      <Real unit="m" min="0.015" max="0.06" start="0.039"/>
    </ScalarVariable>
    <ScalarVariable name="occupant.pelvis.tilt" valueReference="14" description="Settled backward pelvis rotation (backward positive)" causality="parameter" variability="fixed">
      <Real unit="rad" min="-0.2" max="0.2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.element_size" valueReference="15" description="Element size of the buttocks mesh (TET4); initialization time grows steeply below 25 mm" causality="parameter" variability="fixed">
      <Real unit="m" min="0.01" max="0.05" start="0.025"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.cushion_element_size" valueReference="16" description="Largest cell edge of the cushion mesh" causality="parameter" variability="fixed">
      <Real unit="m" min="0.01" max="0.05" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="input.acc_z_range" valueReference="17" description="Largest seat acceleration magnitude the response is sampled for; seat.acc_z must stay within it" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="0" max="8" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="input.acc_z_samples" valueReference="18" description="Sampled accelerations on each side of rest (linear interpolation between them)" causality="parameter" variability="fixed">
      <Integer min="1" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="input.tilt_range" valueReference="19" description="Largest pelvis.tilt_change the response is sampled for (0: the tilt input must stay 0)" causality="parameter" variability="fixed">
      <Real unit="rad" min="0" max="0.1" start="0.035"/>
    </ScalarVariable>
    <ScalarVariable name="solver.force_tolerance" valueReference="20" description="Newton convergence: out-of-balance force below this fraction of the largest force (internal or applied)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.000000000001" max="0.0001" start="0.000000001"/>
    </ScalarVariable>
    <ScalarVariable name="solver.displacement_tolerance" valueReference="21" description="Newton convergence: last correction below this fraction of the load increment's displacement" causality="parameter" variability="fixed">
      <Real unit="1" min="0.000000000001" max="0.0001" start="0.00000001"/>
    </ScalarVariable>
    <ScalarVariable name="solver.max_iterations" valueReference="22" description="Newton iterations per load increment before the increment is halved and tried again" causality="parameter" variability="fixed">
      <Integer min="5" max="200" start="30"/>
    </ScalarVariable>
    <ScalarVariable name="seat.acc_z" valueReference="100" description="Vertical acceleration of the seat frame (up positive); the weights act as under g + seat.acc_z" causality="input" variability="continuous">
      <Real unit="m/s2" min="-8" max="8" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pelvis.tilt_change" valueReference="101" description="Backward pelvis rotation added to occupant.pelvis.tilt (backward positive)" causality="input" variability="continuous">
      <Real unit="rad" min="-0.1" max="0.1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.max" valueReference="200" description="Largest sensor pressure of the 16 x 16 mat (26.875 mm sensors), the resolution the thesis compared" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.mean" valueReference="201" description="Seat force over contact area" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="contact.area" valueReference="202" description="Skin area in contact with the seat" causality="output" variability="continuous">
      <Real unit="m2"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.spd" valueReference="203" description="Seat pressure distribution SPD of the 16 x 16 mat (thesis Eq. 6.1; display in %)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="shear.max" valueReference="204" description="Largest forward (anterior) interface shear stress on the skin" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="shear.min" valueReference="205" description="Largest backward interface shear stress on the skin (negative)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="tissue.von_mises.tuberosities" valueReference="206" description="Peak von Mises stress of the soft tissue under the ischial tuberosities" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="tissue.von_mises.coccyx" valueReference="207" description="Peak von Mises stress of the soft tissue near the coccyx" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="seat.force_z" valueReference="208" description="Vertical force of the seat on the occupant (up positive)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.centre_x" valueReference="209" description="Centre of pressure, lateral (x, left negative)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.centre_y" valueReference="210" description="Centre of pressure, fore-aft (y forward) from the ischial tuberosities" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.peak_nodal" valueReference="211" description="Largest nodal contact pressure on the skin (mesh resolution: grows as the mesh is refined)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[1,1]" valueReference="1000" description="Pressure-mat sensor row 1 (from the back), column 1 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[1,2]" valueReference="1001" description="Pressure-mat sensor row 1 (from the back), column 2 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[1,3]" valueReference="1002" description="Pressure-mat sensor row 1 (from the back), column 3 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[1,4]" valueReference="1003" description="Pressure-mat sensor row 1 (from the back), column 4 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[1,5]" valueReference="1004" description="Pressure-mat sensor row 1 (from the back), column 5 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[1,6]" valueReference="1005" description="Pressure-mat sensor row 1 (from the back), column 6 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[1,7]" valueReference="1006" description="Pressure-mat sensor row 1 (from the back), column 7 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[1,8]" valueReference="1007" description="Pressure-mat sensor row 1 (from the back), column 8 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[1,9]" valueReference="1008" description="Pressure-mat sensor row 1 (from the back), column 9 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[1,10]" valueReference="1009" description="Pressure-mat sensor row 1 (from the back), column 10 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[1,11]" valueReference="1010" description="Pressure-mat sensor row 1 (from the back), column 11 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[1,12]" valueReference="1011" description="Pressure-mat sensor row 1 (from the back), column 12 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[1,13]" valueReference="1012" description="Pressure-mat sensor row 1 (from the back), column 13 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[1,14]" valueReference="1013" description="Pressure-mat sensor row 1 (from the back), column 14 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[1,15]" valueReference="1014" description="Pressure-mat sensor row 1 (from the back), column 15 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[1,16]" valueReference="1015" description="Pressure-mat sensor row 1 (from the back), column 16 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[2,1]" valueReference="1016" description="Pressure-mat sensor row 2 (from the back), column 1 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[2,2]" valueReference="1017" description="Pressure-mat sensor row 2 (from the back), column 2 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[2,3]" valueReference="1018" description="Pressure-mat sensor row 2 (from the back), column 3 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[2,4]" valueReference="1019" description="Pressure-mat sensor row 2 (from the back), column 4 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[2,5]" valueReference="1020" description="Pressure-mat sensor row 2 (from the back), column 5 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[2,6]" valueReference="1021" description="Pressure-mat sensor row 2 (from the back), column 6 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[2,7]" valueReference="1022" description="Pressure-mat sensor row 2 (from the back), column 7 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[2,8]" valueReference="1023" description="Pressure-mat sensor row 2 (from the back), column 8 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[2,9]" valueReference="1024" description="Pressure-mat sensor row 2 (from the back), column 9 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[2,10]" valueReference="1025" description="Pressure-mat sensor row 2 (from the back), column 10 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[2,11]" valueReference="1026" description="Pressure-mat sensor row 2 (from the back), column 11 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[2,12]" valueReference="1027" description="Pressure-mat sensor row 2 (from the back), column 12 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[2,13]" valueReference="1028" description="Pressure-mat sensor row 2 (from the back), column 13 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[2,14]" valueReference="1029" description="Pressure-mat sensor row 2 (from the back), column 14 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[2,15]" valueReference="1030" description="Pressure-mat sensor row 2 (from the back), column 15 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[2,16]" valueReference="1031" description="Pressure-mat sensor row 2 (from the back), column 16 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[3,1]" valueReference="1032" description="Pressure-mat sensor row 3 (from the back), column 1 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[3,2]" valueReference="1033" description="Pressure-mat sensor row 3 (from the back), column 2 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[3,3]" valueReference="1034" description="Pressure-mat sensor row 3 (from the back), column 3 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[3,4]" valueReference="1035" description="Pressure-mat sensor row 3 (from the back), column 4 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[3,5]" valueReference="1036" description="Pressure-mat sensor row 3 (from the back), column 5 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[3,6]" valueReference="1037" description="Pressure-mat sensor row 3 (from the back), column 6 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[3,7]" valueReference="1038" description="Pressure-mat sensor row 3 (from the back), column 7 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[3,8]" valueReference="1039" description="Pressure-mat sensor row 3 (from the back), column 8 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[3,9]" valueReference="1040" description="Pressure-mat sensor row 3 (from the back), column 9 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[3,10]" valueReference="1041" description="Pressure-mat sensor row 3 (from the back), column 10 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[3,11]" valueReference="1042" description="Pressure-mat sensor row 3 (from the back), column 11 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[3,12]" valueReference="1043" description="Pressure-mat sensor row 3 (from the back), column 12 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[3,13]" valueReference="1044" description="Pressure-mat sensor row 3 (from the back), column 13 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[3,14]" valueReference="1045" description="Pressure-mat sensor row 3 (from the back), column 14 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[3,15]" valueReference="1046" description="Pressure-mat sensor row 3 (from the back), column 15 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[3,16]" valueReference="1047" description="Pressure-mat sensor row 3 (from the back), column 16 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[4,1]" valueReference="1048" description="Pressure-mat sensor row 4 (from the back), column 1 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[4,2]" valueReference="1049" description="Pressure-mat sensor row 4 (from the back), column 2 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[4,3]" valueReference="1050" description="Pressure-mat sensor row 4 (from the back), column 3 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[4,4]" valueReference="1051" description="Pressure-mat sensor row 4 (from the back), column 4 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[4,5]" valueReference="1052" description="Pressure-mat sensor row 4 (from the back), column 5 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[4,6]" valueReference="1053" description="Pressure-mat sensor row 4 (from the back), column 6 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[4,7]" valueReference="1054" description="Pressure-mat sensor row 4 (from the back), column 7 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[4,8]" valueReference="1055" description="Pressure-mat sensor row 4 (from the back), column 8 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[4,9]" valueReference="1056" description="Pressure-mat sensor row 4 (from the back), column 9 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[4,10]" valueReference="1057" description="Pressure-mat sensor row 4 (from the back), column 10 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[4,11]" valueReference="1058" description="Pressure-mat sensor row 4 (from the back), column 11 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[4,12]" valueReference="1059" description="Pressure-mat sensor row 4 (from the back), column 12 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[4,13]" valueReference="1060" description="Pressure-mat sensor row 4 (from the back), column 13 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[4,14]" valueReference="1061" description="Pressure-mat sensor row 4 (from the back), column 14 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[4,15]" valueReference="1062" description="Pressure-mat sensor row 4 (from the back), column 15 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[4,16]" valueReference="1063" description="Pressure-mat sensor row 4 (from the back), column 16 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[5,1]" valueReference="1064" description="Pressure-mat sensor row 5 (from the back), column 1 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[5,2]" valueReference="1065" description="Pressure-mat sensor row 5 (from the back), column 2 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[5,3]" valueReference="1066" description="Pressure-mat sensor row 5 (from the back), column 3 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[5,4]" valueReference="1067" description="Pressure-mat sensor row 5 (from the back), column 4 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[5,5]" valueReference="1068" description="Pressure-mat sensor row 5 (from the back), column 5 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[5,6]" valueReference="1069" description="Pressure-mat sensor row 5 (from the back), column 6 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[5,7]" valueReference="1070" description="Pressure-mat sensor row 5 (from the back), column 7 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[5,8]" valueReference="1071" description="Pressure-mat sensor row 5 (from the back), column 8 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[5,9]" valueReference="1072" description="Pressure-mat sensor row 5 (from the back), column 9 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[5,10]" valueReference="1073" description="Pressure-mat sensor row 5 (from the back), column 10 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[5,11]" valueReference="1074" description="Pressure-mat sensor row 5 (from the back), column 11 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[5,12]" valueReference="1075" description="Pressure-mat sensor row 5 (from the back), column 12 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[5,13]" valueReference="1076" description="Pressure-mat sensor row 5 (from the back), column 13 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[5,14]" valueReference="1077" description="Pressure-mat sensor row 5 (from the back), column 14 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[5,15]" valueReference="1078" description="Pressure-mat sensor row 5 (from the back), column 15 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[5,16]" valueReference="1079" description="Pressure-mat sensor row 5 (from the back), column 16 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[6,1]" valueReference="1080" description="Pressure-mat sensor row 6 (from the back), column 1 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[6,2]" valueReference="1081" description="Pressure-mat sensor row 6 (from the back), column 2 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[6,3]" valueReference="1082" description="Pressure-mat sensor row 6 (from the back), column 3 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[6,4]" valueReference="1083" description="Pressure-mat sensor row 6 (from the back), column 4 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[6,5]" valueReference="1084" description="Pressure-mat sensor row 6 (from the back), column 5 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[6,6]" valueReference="1085" description="Pressure-mat sensor row 6 (from the back), column 6 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[6,7]" valueReference="1086" description="Pressure-mat sensor row 6 (from the back), column 7 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[6,8]" valueReference="1087" description="Pressure-mat sensor row 6 (from the back), column 8 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[6,9]" valueReference="1088" description="Pressure-mat sensor row 6 (from the back), column 9 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[6,10]" valueReference="1089" description="Pressure-mat sensor row 6 (from the back), column 10 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[6,11]" valueReference="1090" description="Pressure-mat sensor row 6 (from the back), column 11 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[6,12]" valueReference="1091" description="Pressure-mat sensor row 6 (from the back), column 12 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[6,13]" valueReference="1092" description="Pressure-mat sensor row 6 (from the back), column 13 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[6,14]" valueReference="1093" description="Pressure-mat sensor row 6 (from the back), column 14 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[6,15]" valueReference="1094" description="Pressure-mat sensor row 6 (from the back), column 15 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[6,16]" valueReference="1095" description="Pressure-mat sensor row 6 (from the back), column 16 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[7,1]" valueReference="1096" description="Pressure-mat sensor row 7 (from the back), column 1 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[7,2]" valueReference="1097" description="Pressure-mat sensor row 7 (from the back), column 2 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[7,3]" valueReference="1098" description="Pressure-mat sensor row 7 (from the back), column 3 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[7,4]" valueReference="1099" description="Pressure-mat sensor row 7 (from the back), column 4 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[7,5]" valueReference="1100" description="Pressure-mat sensor row 7 (from the back), column 5 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[7,6]" valueReference="1101" description="Pressure-mat sensor row 7 (from the back), column 6 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[7,7]" valueReference="1102" description="Pressure-mat sensor row 7 (from the back), column 7 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[7,8]" valueReference="1103" description="Pressure-mat sensor row 7 (from the back), column 8 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[7,9]" valueReference="1104" description="Pressure-mat sensor row 7 (from the back), column 9 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[7,10]" valueReference="1105" description="Pressure-mat sensor row 7 (from the back), column 10 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[7,11]" valueReference="1106" description="Pressure-mat sensor row 7 (from the back), column 11 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[7,12]" valueReference="1107" description="Pressure-mat sensor row 7 (from the back), column 12 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[7,13]" valueReference="1108" description="Pressure-mat sensor row 7 (from the back), column 13 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[7,14]" valueReference="1109" description="Pressure-mat sensor row 7 (from the back), column 14 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[7,15]" valueReference="1110" description="Pressure-mat sensor row 7 (from the back), column 15 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[7,16]" valueReference="1111" description="Pressure-mat sensor row 7 (from the back), column 16 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[8,1]" valueReference="1112" description="Pressure-mat sensor row 8 (from the back), column 1 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[8,2]" valueReference="1113" description="Pressure-mat sensor row 8 (from the back), column 2 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[8,3]" valueReference="1114" description="Pressure-mat sensor row 8 (from the back), column 3 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[8,4]" valueReference="1115" description="Pressure-mat sensor row 8 (from the back), column 4 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[8,5]" valueReference="1116" description="Pressure-mat sensor row 8 (from the back), column 5 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[8,6]" valueReference="1117" description="Pressure-mat sensor row 8 (from the back), column 6 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[8,7]" valueReference="1118" description="Pressure-mat sensor row 8 (from the back), column 7 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[8,8]" valueReference="1119" description="Pressure-mat sensor row 8 (from the back), column 8 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[8,9]" valueReference="1120" description="Pressure-mat sensor row 8 (from the back), column 9 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[8,10]" valueReference="1121" description="Pressure-mat sensor row 8 (from the back), column 10 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[8,11]" valueReference="1122" description="Pressure-mat sensor row 8 (from the back), column 11 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[8,12]" valueReference="1123" description="Pressure-mat sensor row 8 (from the back), column 12 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[8,13]" valueReference="1124" description="Pressure-mat sensor row 8 (from the back), column 13 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[8,14]" valueReference="1125" description="Pressure-mat sensor row 8 (from the back), column 14 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[8,15]" valueReference="1126" description="Pressure-mat sensor row 8 (from the back), column 15 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[8,16]" valueReference="1127" description="Pressure-mat sensor row 8 (from the back), column 16 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[9,1]" valueReference="1128" description="Pressure-mat sensor row 9 (from the back), column 1 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[9,2]" valueReference="1129" description="Pressure-mat sensor row 9 (from the back), column 2 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[9,3]" valueReference="1130" description="Pressure-mat sensor row 9 (from the back), column 3 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[9,4]" valueReference="1131" description="Pressure-mat sensor row 9 (from the back), column 4 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[9,5]" valueReference="1132" description="Pressure-mat sensor row 9 (from the back), column 5 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[9,6]" valueReference="1133" description="Pressure-mat sensor row 9 (from the back), column 6 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[9,7]" valueReference="1134" description="Pressure-mat sensor row 9 (from the back), column 7 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[9,8]" valueReference="1135" description="Pressure-mat sensor row 9 (from the back), column 8 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[9,9]" valueReference="1136" description="Pressure-mat sensor row 9 (from the back), column 9 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[9,10]" valueReference="1137" description="Pressure-mat sensor row 9 (from the back), column 10 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[9,11]" valueReference="1138" description="Pressure-mat sensor row 9 (from the back), column 11 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[9,12]" valueReference="1139" description="Pressure-mat sensor row 9 (from the back), column 12 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[9,13]" valueReference="1140" description="Pressure-mat sensor row 9 (from the back), column 13 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[9,14]" valueReference="1141" description="Pressure-mat sensor row 9 (from the back), column 14 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[9,15]" valueReference="1142" description="Pressure-mat sensor row 9 (from the back), column 15 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[9,16]" valueReference="1143" description="Pressure-mat sensor row 9 (from the back), column 16 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[10,1]" valueReference="1144" description="Pressure-mat sensor row 10 (from the back), column 1 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[10,2]" valueReference="1145" description="Pressure-mat sensor row 10 (from the back), column 2 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[10,3]" valueReference="1146" description="Pressure-mat sensor row 10 (from the back), column 3 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[10,4]" valueReference="1147" description="Pressure-mat sensor row 10 (from the back), column 4 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[10,5]" valueReference="1148" description="Pressure-mat sensor row 10 (from the back), column 5 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[10,6]" valueReference="1149" description="Pressure-mat sensor row 10 (from the back), column 6 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[10,7]" valueReference="1150" description="Pressure-mat sensor row 10 (from the back), column 7 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[10,8]" valueReference="1151" description="Pressure-mat sensor row 10 (from the back), column 8 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[10,9]" valueReference="1152" description="Pressure-mat sensor row 10 (from the back), column 9 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[10,10]" valueReference="1153" description="Pressure-mat sensor row 10 (from the back), column 10 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[10,11]" valueReference="1154" description="Pressure-mat sensor row 10 (from the back), column 11 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[10,12]" valueReference="1155" description="Pressure-mat sensor row 10 (from the back), column 12 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[10,13]" valueReference="1156" description="Pressure-mat sensor row 10 (from the back), column 13 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[10,14]" valueReference="1157" description="Pressure-mat sensor row 10 (from the back), column 14 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[10,15]" valueReference="1158" description="Pressure-mat sensor row 10 (from the back), column 15 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[10,16]" valueReference="1159" description="Pressure-mat sensor row 10 (from the back), column 16 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[11,1]" valueReference="1160" description="Pressure-mat sensor row 11 (from the back), column 1 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[11,2]" valueReference="1161" description="Pressure-mat sensor row 11 (from the back), column 2 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[11,3]" valueReference="1162" description="Pressure-mat sensor row 11 (from the back), column 3 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[11,4]" valueReference="1163" description="Pressure-mat sensor row 11 (from the back), column 4 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[11,5]" valueReference="1164" description="Pressure-mat sensor row 11 (from the back), column 5 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[11,6]" valueReference="1165" description="Pressure-mat sensor row 11 (from the back), column 6 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[11,7]" valueReference="1166" description="Pressure-mat sensor row 11 (from the back), column 7 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[11,8]" valueReference="1167" description="Pressure-mat sensor row 11 (from the back), column 8 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[11,9]" valueReference="1168" description="Pressure-mat sensor row 11 (from the back), column 9 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[11,10]" valueReference="1169" description="Pressure-mat sensor row 11 (from the back), column 10 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[11,11]" valueReference="1170" description="Pressure-mat sensor row 11 (from the back), column 11 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[11,12]" valueReference="1171" description="Pressure-mat sensor row 11 (from the back), column 12 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[11,13]" valueReference="1172" description="Pressure-mat sensor row 11 (from the back), column 13 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[11,14]" valueReference="1173" description="Pressure-mat sensor row 11 (from the back), column 14 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[11,15]" valueReference="1174" description="Pressure-mat sensor row 11 (from the back), column 15 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[11,16]" valueReference="1175" description="Pressure-mat sensor row 11 (from the back), column 16 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[12,1]" valueReference="1176" description="Pressure-mat sensor row 12 (from the back), column 1 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[12,2]" valueReference="1177" description="Pressure-mat sensor row 12 (from the back), column 2 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[12,3]" valueReference="1178" description="Pressure-mat sensor row 12 (from the back), column 3 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[12,4]" valueReference="1179" description="Pressure-mat sensor row 12 (from the back), column 4 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[12,5]" valueReference="1180" description="Pressure-mat sensor row 12 (from the back), column 5 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[12,6]" valueReference="1181" description="Pressure-mat sensor row 12 (from the back), column 6 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[12,7]" valueReference="1182" description="Pressure-mat sensor row 12 (from the back), column 7 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[12,8]" valueReference="1183" description="Pressure-mat sensor row 12 (from the back), column 8 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[12,9]" valueReference="1184" description="Pressure-mat sensor row 12 (from the back), column 9 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[12,10]" valueReference="1185" description="Pressure-mat sensor row 12 (from the back), column 10 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[12,11]" valueReference="1186" description="Pressure-mat sensor row 12 (from the back), column 11 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[12,12]" valueReference="1187" description="Pressure-mat sensor row 12 (from the back), column 12 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[12,13]" valueReference="1188" description="Pressure-mat sensor row 12 (from the back), column 13 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[12,14]" valueReference="1189" description="Pressure-mat sensor row 12 (from the back), column 14 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[12,15]" valueReference="1190" description="Pressure-mat sensor row 12 (from the back), column 15 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[12,16]" valueReference="1191" description="Pressure-mat sensor row 12 (from the back), column 16 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[13,1]" valueReference="1192" description="Pressure-mat sensor row 13 (from the back), column 1 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[13,2]" valueReference="1193" description="Pressure-mat sensor row 13 (from the back), column 2 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[13,3]" valueReference="1194" description="Pressure-mat sensor row 13 (from the back), column 3 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[13,4]" valueReference="1195" description="Pressure-mat sensor row 13 (from the back), column 4 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[13,5]" valueReference="1196" description="Pressure-mat sensor row 13 (from the back), column 5 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[13,6]" valueReference="1197" description="Pressure-mat sensor row 13 (from the back), column 6 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[13,7]" valueReference="1198" description="Pressure-mat sensor row 13 (from the back), column 7 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[13,8]" valueReference="1199" description="Pressure-mat sensor row 13 (from the back), column 8 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[13,9]" valueReference="1200" description="Pressure-mat sensor row 13 (from the back), column 9 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[13,10]" valueReference="1201" description="Pressure-mat sensor row 13 (from the back), column 10 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[13,11]" valueReference="1202" description="Pressure-mat sensor row 13 (from the back), column 11 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[13,12]" valueReference="1203" description="Pressure-mat sensor row 13 (from the back), column 12 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[13,13]" valueReference="1204" description="Pressure-mat sensor row 13 (from the back), column 13 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[13,14]" valueReference="1205" description="Pressure-mat sensor row 13 (from the back), column 14 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[13,15]" valueReference="1206" description="Pressure-mat sensor row 13 (from the back), column 15 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[13,16]" valueReference="1207" description="Pressure-mat sensor row 13 (from the back), column 16 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[14,1]" valueReference="1208" description="Pressure-mat sensor row 14 (from the back), column 1 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[14,2]" valueReference="1209" description="Pressure-mat sensor row 14 (from the back), column 2 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[14,3]" valueReference="1210" description="Pressure-mat sensor row 14 (from the back), column 3 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[14,4]" valueReference="1211" description="Pressure-mat sensor row 14 (from the back), column 4 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[14,5]" valueReference="1212" description="Pressure-mat sensor row 14 (from the back), column 5 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[14,6]" valueReference="1213" description="Pressure-mat sensor row 14 (from the back), column 6 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[14,7]" valueReference="1214" description="Pressure-mat sensor row 14 (from the back), column 7 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[14,8]" valueReference="1215" description="Pressure-mat sensor row 14 (from the back), column 8 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[14,9]" valueReference="1216" description="Pressure-mat sensor row 14 (from the back), column 9 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[14,10]" valueReference="1217" description="Pressure-mat sensor row 14 (from the back), column 10 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[14,11]" valueReference="1218" description="Pressure-mat sensor row 14 (from the back), column 11 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[14,12]" valueReference="1219" description="Pressure-mat sensor row 14 (from the back), column 12 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[14,13]" valueReference="1220" description="Pressure-mat sensor row 14 (from the back), column 13 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[14,14]" valueReference="1221" description="Pressure-mat sensor row 14 (from the back), column 14 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[14,15]" valueReference="1222" description="Pressure-mat sensor row 14 (from the back), column 15 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[14,16]" valueReference="1223" description="Pressure-mat sensor row 14 (from the back), column 16 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[15,1]" valueReference="1224" description="Pressure-mat sensor row 15 (from the back), column 1 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[15,2]" valueReference="1225" description="Pressure-mat sensor row 15 (from the back), column 2 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[15,3]" valueReference="1226" description="Pressure-mat sensor row 15 (from the back), column 3 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[15,4]" valueReference="1227" description="Pressure-mat sensor row 15 (from the back), column 4 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[15,5]" valueReference="1228" description="Pressure-mat sensor row 15 (from the back), column 5 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[15,6]" valueReference="1229" description="Pressure-mat sensor row 15 (from the back), column 6 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[15,7]" valueReference="1230" description="Pressure-mat sensor row 15 (from the back), column 7 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[15,8]" valueReference="1231" description="Pressure-mat sensor row 15 (from the back), column 8 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[15,9]" valueReference="1232" description="Pressure-mat sensor row 15 (from the back), column 9 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[15,10]" valueReference="1233" description="Pressure-mat sensor row 15 (from the back), column 10 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[15,11]" valueReference="1234" description="Pressure-mat sensor row 15 (from the back), column 11 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[15,12]" valueReference="1235" description="Pressure-mat sensor row 15 (from the back), column 12 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[15,13]" valueReference="1236" description="Pressure-mat sensor row 15 (from the back), column 13 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[15,14]" valueReference="1237" description="Pressure-mat sensor row 15 (from the back), column 14 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[15,15]" valueReference="1238" description="Pressure-mat sensor row 15 (from the back), column 15 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[15,16]" valueReference="1239" description="Pressure-mat sensor row 15 (from the back), column 16 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[16,1]" valueReference="1240" description="Pressure-mat sensor row 16 (from the back), column 1 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[16,2]" valueReference="1241" description="Pressure-mat sensor row 16 (from the back), column 2 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[16,3]" valueReference="1242" description="Pressure-mat sensor row 16 (from the back), column 3 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[16,4]" valueReference="1243" description="Pressure-mat sensor row 16 (from the back), column 4 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[16,5]" valueReference="1244" description="Pressure-mat sensor row 16 (from the back), column 5 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[16,6]" valueReference="1245" description="Pressure-mat sensor row 16 (from the back), column 6 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[16,7]" valueReference="1246" description="Pressure-mat sensor row 16 (from the back), column 7 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[16,8]" valueReference="1247" description="Pressure-mat sensor row 16 (from the back), column 8 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[16,9]" valueReference="1248" description="Pressure-mat sensor row 16 (from the back), column 9 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[16,10]" valueReference="1249" description="Pressure-mat sensor row 16 (from the back), column 10 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[16,11]" valueReference="1250" description="Pressure-mat sensor row 16 (from the back), column 11 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[16,12]" valueReference="1251" description="Pressure-mat sensor row 16 (from the back), column 12 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[16,13]" valueReference="1252" description="Pressure-mat sensor row 16 (from the back), column 13 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[16,14]" valueReference="1253" description="Pressure-mat sensor row 16 (from the back), column 14 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[16,15]" valueReference="1254" description="Pressure-mat sensor row 16 (from the back), column 15 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure.map[16,16]" valueReference="1255" description="Pressure-mat sensor row 16 (from the back), column 16 (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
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
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
