<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table of OrigamiRobot; do not edit. To regenerate, run the test
     tests/model_description.rs with UPDATE_MODEL_DESCRIPTION=1 set. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="OrigamiRobot"
  guid="{69f4029d-dfc6-363a-7ecc-6e666c1307b6}"
  description="Origami-wheel robot of Fonseca &amp; Savi (2020): two deformable waterbomb wheels with SMA actuators on a rigid chassis"
  author="The origami_robot developers"
  version="0.1.0"
  copyright="Copyright 2026 the origami_robot developers"
  license="MIT"
  generationTool="origami_robot 0.1.0"
  generationDateAndTime="2026-12-16T00:00:00Z"
  variableNamingConvention="structured"
  numberOfEventIndicators="2">
  <ModelExchange
    modelIdentifier="OrigamiRobot"
    completedIntegratorStepNotNeeded="false"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>
  <CoSimulation
    modelIdentifier="OrigamiRobot"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="1"
    canRunAsynchronuously="false"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" offset="-273.15"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="Pa/K">
      <BaseUnit kg="1" m="-1" s="-2" K="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="DriveMode" description="How the wheels are driven">
      <Enumeration>
        <Item name="torque" value="1" description="The motor torques tau_A, tau_B are inputs"/>
        <Item name="speed" value="2" description="A speed servo applies one common torque so that v follows v_ref (time constant T_v)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="LiftOff" description="What the FMU does when the floor would have to pull a wheel down">
      <Enumeration>
        <Item name="ignore" value="1" description="No check: the event indicators are constant 1 and cost nothing"/>
        <Item name="warn" value="2" description="A warning, once per run and wheel, the first time its normal force is negative"/>
        <Item name="stop" value="3" description="The run ends where a normal force crosses zero (fmi2Discard in Co-Simulation, terminateSimulation in Model Exchange)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="InvalidInputs" description="What the FMU does with an input value it cannot use">
      <Enumeration>
        <Item name="refuse" value="1" description="The call is an error and changes nothing"/>
        <Item name="hold" value="2" description="The input keeps its previous value, reported in the log (at most 10 times in a row)"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes and other events of the FMU"/>
    <Category name="logStatusWarning" description="Messages returned with fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages returned with fmi2Discard (state outside the model&apos;s domain)"/>
    <Category name="logStatusError" description="Messages returned with fmi2Error (wrong use, invalid values)"/>
    <Category name="logStatusFatal" description="Messages returned with fmi2Fatal (internal failure)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="30.0" tolerance="1e-6" stepSize="0.0001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable
      name="T_A"
      valueReference="0"
      description="Temperature of the SMA springs of wheel A (left)"
      causality="input"
      variability="continuous">
      <Real unit="K" displayUnit="degC" min="200.0" max="500.0" start="288.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable
      name="T_B"
      valueReference="1"
      description="Temperature of the SMA springs of wheel B (right)"
      causality="input"
      variability="continuous">
      <Real unit="K" displayUnit="degC" min="200.0" max="500.0" start="288.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable
      name="tau_A"
      valueReference="2"
      description="Motor torque on wheel A (used in torque drive mode)"
      causality="input"
      variability="continuous">
      <Real unit="N.m" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable
      name="tau_B"
      valueReference="3"
      description="Motor torque on wheel B (used in torque drive mode)"
      causality="input"
      variability="continuous">
      <Real unit="N.m" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable
      name="F_A"
      valueReference="4"
      description="Soil force on the radius coordinate of wheel A (positive opens the wheel)"
      causality="input"
      variability="continuous">
      <Real unit="N" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable
      name="F_B"
      valueReference="5"
      description="Soil force on the radius coordinate of wheel B (positive opens the wheel)"
      causality="input"
      variability="continuous">
      <Real unit="N" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable
      name="v_ref"
      valueReference="6"
      description="Forward-speed setpoint of the speed servo (used in speed drive mode)"
      causality="input"
      variability="continuous">
      <Real unit="m/s" min="-100.0" max="100.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable
      name="x"
      valueReference="7"
      description="x position of H, the floor point midway between the wheel contacts"
      causality="output"
      variability="continuous"
      initial="exact">
      <Real unit="m" nominal="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable
      name="y"
      valueReference="8"
      description="y position of H, the floor point midway between the wheel contacts"
      causality="output"
      variability="continuous"
      initial="exact">
      <Real unit="m" nominal="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable
      name="Phi"
      valueReference="9"
      description="Yaw angle (heading) of the robot"
      causality="output"
      variability="continuous"
      initial="exact">
      <Real unit="rad" displayUnit="deg" nominal="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable
      name="R_A"
      valueReference="10"
      description="Radius of the origami wheel A"
      causality="output"
      variability="continuous"
      initial="exact">
      <Real unit="m" nominal="0.1" start="0.1418444364849405"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable
      name="R_B"
      valueReference="11"
      description="Radius of the origami wheel B"
      causality="output"
      variability="continuous"
      initial="exact">
      <Real unit="m" nominal="0.1" start="0.1418444364849405"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable
      name="v"
      valueReference="12"
      description="Forward speed of H"
      causality="output"
      variability="continuous"
      initial="exact">
      <Real unit="m/s" nominal="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable
      name="Phi_dot"
      valueReference="13"
      description="Yaw rate"
      causality="output"
      variability="continuous"
      initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" nominal="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable
      name="R_A_dot"
      valueReference="14"
      description="Rate of change of the radius of wheel A"
      causality="output"
      variability="continuous"
      initial="exact">
      <Real unit="m/s" nominal="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable
      name="R_B_dot"
      valueReference="15"
      description="Rate of change of the radius of wheel B"
      causality="output"
      variability="continuous"
      initial="exact">
      <Real unit="m/s" nominal="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable
      name="der(x)"
      valueReference="16"
      description="Time derivative of x"
      causality="local"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s" derivative="8"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable
      name="der(y)"
      valueReference="17"
      description="Time derivative of y"
      causality="local"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s" derivative="9"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable
      name="der(Phi)"
      valueReference="18"
      description="Time derivative of Phi"
      causality="local"
      variability="continuous"
      initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="10"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable
      name="der(R_A)"
      valueReference="19"
      description="Time derivative of R_A"
      causality="local"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s" derivative="11"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable
      name="der(R_B)"
      valueReference="20"
      description="Time derivative of R_B"
      causality="local"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s" derivative="12"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable
      name="der(v)"
      valueReference="21"
      description="Forward acceleration"
      causality="local"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s2" derivative="13"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable
      name="der(Phi_dot)"
      valueReference="22"
      description="Yaw acceleration"
      causality="local"
      variability="continuous"
      initial="calculated">
      <Real unit="rad/s2" derivative="14"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable
      name="der(R_A_dot)"
      valueReference="23"
      description="Radial acceleration of wheel A"
      causality="local"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s2" derivative="15"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable
      name="der(R_B_dot)"
      valueReference="24"
      description="Radial acceleration of wheel B"
      causality="local"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s2" derivative="16"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable
      name="theta"
      valueReference="25"
      description="Roll angle of the robot (positive when R_A &lt; R_B)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable
      name="omega_A"
      valueReference="26"
      description="Spin rate of wheel A relative to the chassis"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable
      name="omega_B"
      valueReference="27"
      description="Spin rate of wheel B relative to the chassis"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable
      name="E_kin"
      valueReference="28"
      description="Kinetic energy"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable
      name="E_pot"
      valueReference="29"
      description="Potential energy (SMA + bias springs + gravity)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable
      name="E_total"
      valueReference="30"
      description="Total mechanical energy E_kin + E_pot"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable
      name="E_SMA_A"
      valueReference="31"
      description="Energy of the SMA springs of wheel A"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable
      name="E_SMA_B"
      valueReference="32"
      description="Energy of the SMA springs of wheel B"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable
      name="E_bias_A"
      valueReference="33"
      description="Energy of the bias spring of wheel A"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable
      name="E_bias_B"
      valueReference="34"
      description="Energy of the bias spring of wheel B"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable
      name="E_grav"
      valueReference="35"
      description="Gravitational potential energy"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable
      name="tau_A_applied"
      valueReference="36"
      description="Torque actually applied to wheel A (input or speed servo)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable
      name="tau_B_applied"
      valueReference="37"
      description="Torque actually applied to wheel B (input or speed servo)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable
      name="x_contact_A"
      valueReference="38"
      description="x position of the floor contact of wheel A"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable
      name="y_contact_A"
      valueReference="39"
      description="y position of the floor contact of wheel A"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable
      name="x_contact_B"
      valueReference="40"
      description="x position of the floor contact of wheel B"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable
      name="y_contact_B"
      valueReference="41"
      description="y position of the floor contact of wheel B"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable
      name="x_G"
      valueReference="42"
      description="x position of the axle midpoint G"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable
      name="y_G"
      valueReference="43"
      description="y position of the axle midpoint G"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable
      name="z_G"
      valueReference="44"
      description="Height of the axle midpoint G above the floor"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable
      name="half_track"
      valueReference="45"
      description="Half-track w: lateral distance from H to each wheel contact"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable
      name="L1_A"
      valueReference="46"
      description="Length of the SMA springs of wheel A"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable
      name="L1_B"
      valueReference="47"
      description="Length of the SMA springs of wheel B"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable
      name="L1_A_dot"
      valueReference="48"
      description="Rate of change of the length of the SMA springs of wheel A"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable
      name="L1_B_dot"
      valueReference="49"
      description="Rate of change of the length of the SMA springs of wheel B"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable
      name="L2_A"
      valueReference="50"
      description="Half-length of the bias spring of wheel A"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable
      name="L2_B"
      valueReference="51"
      description="Half-length of the bias spring of wheel B"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable
      name="P_motor"
      valueReference="52"
      description="Power input of the motors"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable
      name="P_soil"
      valueReference="53"
      description="Power input of the soil forces"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable
      name="P_diss"
      valueReference="54"
      description="Dissipated power (rolling resistance and origami damping)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable
      name="drive_mode"
      valueReference="55"
      description="How the wheels are driven: torque (tau_A, tau_B are inputs) or speed (servo on v_ref)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Enumeration declaredType="DriveMode" start="1"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable
      name="xi"
      valueReference="56"
      description="Origami (radial) viscous damping"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="N.s/m" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable
      name="xi_w"
      valueReference="57"
      description="Wheel rolling-resistance coefficient"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="N.m.s/rad" min="0.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable
      name="m_G"
      valueReference="58"
      description="Chassis mass"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="kg" min="2.2250738585072014e-308" start="0.1"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable
      name="m_W"
      valueReference="59"
      description="Mass of one wheel including its two end plates"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="kg" min="2.2250738585072014e-308" start="0.032"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable
      name="M"
      valueReference="60"
      description="Mass of one acrylic end plate"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="kg" min="0.0" start="0.012"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable
      name="r_plate"
      valueReference="61"
      description="Radius of an end plate (a uniform disc)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" min="0.0" start="0.03"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable
      name="d"
      valueReference="62"
      description="Half-distance between the wheel centres along the axle"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" min="2.2250738585072014e-308" start="0.25"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable
      name="chassis_lx"
      valueReference="63"
      description="Chassis box length along the driving direction"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" min="0.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable
      name="chassis_ly"
      valueReference="64"
      description="Chassis box length along the axle"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" min="0.0" start="0.16"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable
      name="chassis_lz"
      valueReference="65"
      description="Chassis box height"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" min="0.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable
      name="g"
      valueReference="66"
      description="Gravitational acceleration"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m/s2" min="0.0" start="9.81"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable
      name="T_v"
      valueReference="67"
      description="Time constant of the speed servo (speed drive mode only)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" min="0.001" start="0.05"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable
      name="c1"
      valueReference="68"
      description="Falk coefficient c1 of the SMA springs (Eq. 27)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="Pa/K" min="2.2250738585072014e-308" start="5000000.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable
      name="c2"
      valueReference="69"
      description="Falk coefficient c2 of the SMA springs (Eq. 27)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="Pa" min="2.2250738585072014e-308" start="70000000000.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable
      name="c3"
      valueReference="70"
      description="Falk coefficient c3 of the SMA springs (Eq. 27)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="Pa" min="2.2250738585072014e-308" start="7000000000000.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable
      name="T_M"
      valueReference="71"
      description="Martensite temperature of the SMA"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="K" displayUnit="degC" min="200.0" max="500.0" start="291.4"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable
      name="d_S"
      valueReference="72"
      description="Wire diameter of an SMA spring"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" min="2.2250738585072014e-308" start="0.001"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable
      name="D_S"
      valueReference="73"
      description="Coil diameter of an SMA spring"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" min="2.2250738585072014e-308" start="0.0025"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable
      name="N_S"
      valueReference="74"
      description="Number of active coils of an SMA spring"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="1" min="2.2250738585072014e-308" start="10.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable
      name="n_SMA"
      valueReference="75"
      description="Number of SMA springs around each wheel"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="1" min="0.0" start="8.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable
      name="L1_0"
      valueReference="76"
      description="Stress-free (austenite) length of one SMA spring"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" min="2.2250738585072014e-308" max="1.0" start="0.087655"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable
      name="G_E"
      valueReference="77"
      description="Shear modulus of the bias spring"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="Pa" min="2.2250738585072014e-308" start="30000000000.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable
      name="d_E"
      valueReference="78"
      description="Wire diameter of the bias spring"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" min="2.2250738585072014e-308" start="0.002"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable
      name="D_E"
      valueReference="79"
      description="Coil diameter of the bias spring"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" min="2.2250738585072014e-308" start="0.03"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable
      name="N_E"
      valueReference="80"
      description="Number of active coils of the bias spring"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="1" min="2.2250738585072014e-308" start="40.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable
      name="L2_0"
      valueReference="81"
      description="Free half-length of the bias spring"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" min="2.2250738585072014e-308" max="1.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable
      name="a"
      valueReference="82"
      description="Panel length a of the waterbomb cell (Eq. 3: L1 = 2 a sin(theta_c))"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" min="2.2250738585072014e-308" start="0.0625"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable
      name="b"
      valueReference="83"
      description="Panel length b of the waterbomb cell (Eqs. 1-2)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" min="2.2250738585072014e-308" start="0.07"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable
      name="r"
      valueReference="84"
      description="End radius r of the waterbomb cell (Eq. 2)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" min="0.0" start="0.015"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable
      name="lambda"
      valueReference="85"
      description="Sector angle lambda of the waterbomb cell (Eq. 6)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="rad" displayUnit="deg" min="2.2250738585072014e-308" max="1.5707963267948963" start="0.6981317007977318"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable
      name="m_t"
      valueReference="86"
      description="Total mass m_G + 2 m_W"
      causality="calculatedParameter"
      variability="fixed"
      initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable
      name="k_E"
      valueReference="87"
      description="Stiffness of the bias spring G_E d_E^4 / (8 D_E^3 N_E)"
      causality="calculatedParameter"
      variability="fixed"
      initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable
      name="T_A_austenite"
      valueReference="88"
      description="Austenite temperature T_M + c2^2/(4 c1 c3): above it only the austenite well remains"
      causality="calculatedParameter"
      variability="fixed"
      initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable
      name="R_closed"
      valueReference="89"
      description="Smallest wheel radius (fully closed origami cell)"
      causality="calculatedParameter"
      variability="fixed"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable
      name="R_open"
      valueReference="90"
      description="Largest wheel radius (fully open origami cell)"
      causality="calculatedParameter"
      variability="fixed"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable
      name="N_A"
      valueReference="91"
      description="Normal force of the floor on wheel A, upward (negative: the bilateral contact pulls; a real wheel would lift off)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable
      name="N_B"
      valueReference="92"
      description="Normal force of the floor on wheel B, upward (negative: the bilateral contact pulls; a real wheel would lift off)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable
      name="F_lat"
      valueReference="93"
      description="Lateral force of the floor at H, towards the robot&apos;s left (the no-side-slip constraint)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable
      name="contact_ok"
      valueReference="94"
      description="1 while the floor pushes on both wheels (N_A, N_B &gt;= 0), 0 while the bilateral contact holds a wheel down (the real robot would hop)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable
      name="lift_off"
      valueReference="95"
      description="What the FMU does when the floor would have to pull a wheel down (a negative N_A or N_B): ignore, warn (once per run and wheel) or stop the run at the crossing"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Enumeration declaredType="LiftOff" start="2"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable
      name="invalid_inputs"
      valueReference="96"
      description="What the FMU does with an input value it cannot use (not finite, outside its range, physically meaningless): refuse the call (an error) or hold the previous value (reported in the log; the 11th hold of the same input in a row is an error)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Enumeration declaredType="InvalidInputs" start="1"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable
      name="delta1"
      valueReference="97"
      description="Built-in soil force on both wheels, added to F_A and F_B: F_i = delta1 sin(omega1 t + rho) + delta2_i sin(omega2 t + rho); amplitude of the first harmonic (0 with delta2_A = delta2_B = 0: off)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable
      name="omega1"
      valueReference="98"
      description="Built-in soil force: angular frequency of the first harmonic"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="200.0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable
      name="delta2_A"
      valueReference="99"
      description="Built-in soil force: amplitude of the second harmonic on wheel A"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable
      name="delta2_B"
      valueReference="100"
      description="Built-in soil force: amplitude of the second harmonic on wheel B"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable
      name="omega2"
      valueReference="101"
      description="Built-in soil force: angular frequency of the second harmonic"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="300.0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable
      name="rho"
      valueReference="102"
      description="Built-in soil force: phase of both harmonics"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable
      name="F_A_applied"
      valueReference="103"
      description="Soil force on the radius of wheel A that the equations see: the input F_A plus the built-in soil force"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable
      name="F_B_applied"
      valueReference="104"
      description="Soil force on the radius of wheel B that the equations see: the input F_B plus the built-in soil force"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable
      name="max_steps"
      valueReference="105"
      description="Most internal steps (accepted, rejected or discarded trials of the embedded solver, and time events) one DoStep may take; a step that needs more stops with fmi2Discard at the last accepted point (fmi2LastSuccessfulTime), naming what made it slow"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Integer start="100000"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable
      name="inputs_held"
      valueReference="106"
      description="Input values held so far under invalid_inputs = hold (a value that could not be used, replaced by the input&apos;s previous one): a master can watch it for stale inputs"
      causality="output"
      variability="discrete"
      initial="calculated">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="8" dependencies="8" dependenciesKind="constant"/>
      <Unknown index="9" dependencies="9" dependenciesKind="constant"/>
      <Unknown index="10" dependencies="10" dependenciesKind="constant"/>
      <Unknown index="11" dependencies="11" dependenciesKind="constant"/>
      <Unknown index="12" dependencies="12" dependenciesKind="constant"/>
      <Unknown index="13" dependencies="13" dependenciesKind="constant"/>
      <Unknown index="14" dependencies="14" dependenciesKind="constant"/>
      <Unknown index="15" dependencies="15" dependenciesKind="constant"/>
      <Unknown index="16" dependencies="16" dependenciesKind="constant"/>
      <Unknown index="26" dependencies="11 12" dependenciesKind="dependent dependent"/>
      <Unknown index="27" dependencies="11 12 13 14" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="11 12 13 14" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="29" dependencies="11 12 13 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="1 2 11 12" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="1 2 11 12 13 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="1 11" dependenciesKind="dependent dependent"/>
      <Unknown index="33" dependencies="2 12" dependenciesKind="dependent dependent"/>
      <Unknown index="34" dependencies="11" dependenciesKind="dependent"/>
      <Unknown index="35" dependencies="12" dependenciesKind="dependent"/>
      <Unknown index="36" dependencies="11 12" dependenciesKind="dependent dependent"/>
      <Unknown index="37" dependencies="3 7 11 12 13 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="4 7 11 12 13 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="8 10 11 12" dependenciesKind="constant dependent dependent dependent"/>
      <Unknown index="40" dependencies="9 10 11 12" dependenciesKind="constant dependent dependent dependent"/>
      <Unknown index="41" dependencies="8 10 11 12" dependenciesKind="constant dependent dependent dependent"/>
      <Unknown index="42" dependencies="9 10 11 12" dependenciesKind="constant dependent dependent dependent"/>
      <Unknown index="43" dependencies="8 10 11 12" dependenciesKind="constant dependent dependent dependent"/>
      <Unknown index="44" dependencies="9 10 11 12" dependenciesKind="constant dependent dependent dependent"/>
      <Unknown index="45" dependencies="11 12" dependenciesKind="dependent dependent"/>
      <Unknown index="46" dependencies="11 12" dependenciesKind="dependent dependent"/>
      <Unknown index="47" dependencies="11" dependenciesKind="dependent"/>
      <Unknown index="48" dependencies="12" dependenciesKind="dependent"/>
      <Unknown index="49" dependencies="15" dependenciesKind="dependent"/>
      <Unknown index="50" dependencies="16" dependenciesKind="dependent"/>
      <Unknown index="51" dependencies="11" dependenciesKind="dependent"/>
      <Unknown index="52" dependencies="12" dependenciesKind="dependent"/>
      <Unknown index="53" dependencies="3 4 7 11 12 13 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="5 6 15 16" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="11 12 13 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7 11 12 13 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 7 11 12 13 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 11 12 13 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="95" dependencies="1 2 3 4 5 6 7 11 12 13 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="104" dependencies="5" dependenciesKind="constant"/>
      <Unknown index="105" dependencies="6" dependenciesKind="constant"/>
      <Unknown index="107" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="17" dependencies="10 13" dependenciesKind="dependent dependent"/>
      <Unknown index="18" dependencies="10 13" dependenciesKind="dependent dependent"/>
      <Unknown index="19" dependencies="14" dependenciesKind="constant"/>
      <Unknown index="20" dependencies="15" dependenciesKind="constant"/>
      <Unknown index="21" dependencies="16" dependenciesKind="constant"/>
      <Unknown index="22" dependencies="3 4 7 11 12 13 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="3 4 7 11 12 13 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="1 2 5 6 11 12 13 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="1 2 5 6 11 12 13 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="17" dependencies="10 13" dependenciesKind="dependent dependent"/>
      <Unknown index="18" dependencies="10 13" dependenciesKind="dependent dependent"/>
      <Unknown index="19" dependencies="14" dependenciesKind="constant"/>
      <Unknown index="20" dependencies="15" dependenciesKind="constant"/>
      <Unknown index="21" dependencies="16" dependenciesKind="constant"/>
      <Unknown index="22" dependencies="3 4 7 11 12 13 14 15 16 56 58 59 60 61 62 63 64 65 66 68 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="3 4 7 11 12 13 14 15 16 56 58 59 60 61 62 63 64 65 66 68 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="1 2 5 6 11 12 13 14 15 16 57 59 60 61 62 63 65 66 67 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 98 99 100 101 102 103" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="1 2 5 6 11 12 13 14 15 16 57 59 60 61 62 63 65 66 67 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 98 99 100 101 102 103" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="11 12 63" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="27" dependencies="11 12 13 14 63" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="11 12 13 14 63" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="29" dependencies="11 12 13 14 15 16 59 60 61 62 63 64 65 66 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="1 2 11 12 59 60 63 67 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="1 2 11 12 13 14 15 16 59 60 61 62 63 64 65 66 67 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="1 11 69 70 71 72 73 74 75 76 77" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="2 12 69 70 71 72 73 74 75 76 77" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="11 78 79 80 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="12 78 79 80 81 82 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="11 12 59 60 63 67" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="3 7 11 12 13 14 15 16 56 58 59 60 61 62 63 64 65 66 68 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="4 7 11 12 13 14 15 16 56 58 59 60 61 62 63 64 65 66 68 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="8 10 11 12 63" dependenciesKind="constant dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="9 10 11 12 63" dependenciesKind="constant dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="8 10 11 12 63" dependenciesKind="constant dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="9 10 11 12 63" dependenciesKind="constant dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="8 10 11 12 63" dependenciesKind="constant dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="9 10 11 12 63" dependenciesKind="constant dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="11 12 63" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="46" dependencies="11 12 63" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="47" dependencies="11" dependenciesKind="dependent"/>
      <Unknown index="48" dependencies="12" dependenciesKind="dependent"/>
      <Unknown index="49" dependencies="15" dependenciesKind="dependent"/>
      <Unknown index="50" dependencies="16" dependenciesKind="dependent"/>
      <Unknown index="51" dependencies="11 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="12 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="3 4 7 11 12 13 14 15 16 56 58 59 60 61 62 63 64 65 66 68 83 84 85 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="5 6 15 16 98 99 100 101 102 103" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="11 12 13 14 15 16 57 58 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="59 60" dependenciesKind="dependent dependent"/>
      <Unknown index="88" dependencies="78 79 80 81" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="89" dependencies="69 70 71 72" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="90" dependencies="83" dependenciesKind="dependent"/>
      <Unknown index="91" dependencies="83" dependenciesKind="dependent"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7 11 12 13 14 15 16 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 98 99 100 101 102 103" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 7 11 12 13 14 15 16 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 98 99 100 101 102 103" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 11 12 13 14 15 16 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 98 99 100 101 102 103" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="95" dependencies="1 2 3 4 5 6 7 11 12 13 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="104" dependencies="5 98 99 100 102 103" dependenciesKind="constant dependent dependent dependent dependent dependent"/>
      <Unknown index="105" dependencies="6 98 99 101 102 103" dependenciesKind="constant dependent dependent dependent dependent dependent"/>
      <Unknown index="107" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
