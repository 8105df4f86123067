<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table of Steering; do not edit. To regenerate, run the test
     tests/model_description.rs with UPDATE_MODEL_DESCRIPTION=1 set. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Steering"
  guid="{2aabc97a-fad4-1ef7-9591-b00983372965}"
  description="Path-following controller of the origami-wheel robot: steers by heating one wheel&apos;s SMA springs, sampled every T_s, never above T_max"
  author="The origami_robot developers"
  version="0.1.0"
  copyright="Copyright 2026 the origami_robot developers"
  license="MIT"
  generationTool="origami_robot 0.1.0"
  generationDateAndTime="2026-12-16T00:00:00Z"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <ModelExchange
    modelIdentifier="Steering"
    completedIntegratorStepNotNeeded="false"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>
  <CoSimulation
    modelIdentifier="Steering"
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
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="A2/K">
      <BaseUnit A="2" K="-1"/>
    </Unit>
    <Unit name="A2/(K.s)">
      <BaseUnit s="-1" A="2" K="-1"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" offset="-273.15"/>
    </Unit>
    <Unit name="K/rad">
      <BaseUnit K="1" rad="-1"/>
    </Unit>
    <Unit name="K/s">
      <BaseUnit s="-1" K="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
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
  <DefaultExperiment startTime="0.0" stopTime="40.0" tolerance="1e-6" stepSize="0.05"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable
      name="x_G"
      valueReference="0"
      description="x position of the robot&apos;s axle midpoint G"
      causality="input"
      variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable
      name="y_G"
      valueReference="1"
      description="y position of the robot&apos;s axle midpoint G"
      causality="input"
      variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable
      name="Phi"
      valueReference="2"
      description="Heading of the robot (counter-clockwise, unwrapped)"
      causality="input"
      variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable
      name="T_A"
      valueReference="3"
      description="SMA temperature of wheel A (left)"
      causality="input"
      variability="continuous">
      <Real unit="K" displayUnit="degC" min="200.0" max="500.0" start="288.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable
      name="T_B"
      valueReference="4"
      description="SMA temperature of wheel B (right)"
      causality="input"
      variability="continuous">
      <Real unit="K" displayUnit="degC" min="200.0" max="500.0" start="288.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable
      name="I_A"
      valueReference="5"
      description="Heater current of wheel A (held between samples)"
      causality="output"
      variability="discrete"
      initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable
      name="I_B"
      valueReference="6"
      description="Heater current of wheel B (held between samples)"
      causality="output"
      variability="discrete"
      initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable
      name="waypoint"
      valueReference="7"
      description="Index of the waypoint steered to (0-based; n_wp when all are passed)"
      causality="output"
      variability="discrete"
      initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable
      name="mode"
      valueReference="8"
      description="0 straight, 1 turning left, 2 turning right, 3 releasing both wheels, 4 fault (current too low), 5 done"
      causality="output"
      variability="discrete"
      initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable
      name="unreachable"
      valueReference="9"
      description="1 while the last waypoint given up as unreachable is flagged, else 0"
      causality="output"
      variability="discrete"
      initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable
      name="n_unreachable"
      valueReference="10"
      description="Number of waypoints given up as unreachable"
      causality="output"
      variability="discrete"
      initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable
      name="current_too_low"
      valueReference="11"
      description="1 if the current limit cannot close a wheel (both currents are then off), else 0"
      causality="output"
      variability="discrete"
      initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable
      name="saturated"
      valueReference="12"
      description="1 if a heater current is at its limit I_max, else 0"
      causality="output"
      variability="discrete"
      initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable
      name="guard"
      valueReference="13"
      description="1 if a current was cut by the T_max guard, else 0"
      causality="output"
      variability="discrete"
      initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable
      name="heading_error"
      valueReference="14"
      description="Heading error to the look-ahead point"
      causality="output"
      variability="discrete"
      initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable
      name="predicted_error"
      valueReference="15"
      description="Heading error predicted from the yaw rate (what the turn decision uses)"
      causality="output"
      variability="discrete"
      initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable
      name="yaw_rate"
      valueReference="16"
      description="Filtered yaw rate"
      causality="output"
      variability="discrete"
      initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable
      name="T_s"
      valueReference="17"
      description="Sample period"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" min="0.001" max="1.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable
      name="n_wp"
      valueReference="18"
      description="Number of waypoints in use (1 .. 32)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Integer start="4"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable
      name="r_accept"
      valueReference="19"
      description="A waypoint counts as reached within this distance"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" min="2.2250738585072014e-308" start="1.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable
      name="r_pass"
      valueReference="20"
      description="A waypoint behind the robot within this distance counts as passed"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" min="2.2250738585072014e-308" start="2.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable
      name="t_lead"
      valueReference="21"
      description="Extra lead of the switch to the next waypoint"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable
      name="lookahead"
      valueReference="22"
      description="Look-ahead distance along the segment"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" min="0.0" start="6.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable
      name="I_max"
      valueReference="23"
      description="Current limit of each heater"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="0.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable
      name="T_max"
      valueReference="24"
      description="Highest SMA temperature ever allowed (overheating degrades NiTi)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="K" displayUnit="degC" min="200.0" max="500.0" start="363.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable
      name="T_guard"
      valueReference="25"
      description="The current is cut when T &gt;= T_max - T_guard"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="K" displayUnit="degC" min="0.0" max="300.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable
      name="T_close"
      valueReference="26"
      description="Temperature above which an open wheel snaps closed"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="K" displayUnit="degC" min="200.0" max="500.0" start="343.5"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable
      name="T_open"
      valueReference="27"
      description="Temperature below which a closed wheel reopens"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="K" displayUnit="degC" min="200.0" max="500.0" start="317.5"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable
      name="T_confirm"
      valueReference="28"
      description="Margin past T_close / T_open that confirms a phase change"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="K" displayUnit="degC" min="0.0" max="300.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable
      name="T_heat"
      valueReference="29"
      description="Set point while closing a wheel"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="K" displayUnit="degC" min="200.0" max="500.0" start="349.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable
      name="T_hold"
      valueReference="30"
      description="Set point holding a closed wheel"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="K" displayUnit="degC" min="200.0" max="500.0" start="322.5"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable
      name="T_ready"
      valueReference="31"
      description="Set point holding an open wheel ready to close"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="K" displayUnit="degC" min="200.0" max="500.0" start="325.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable
      name="k_trim"
      valueReference="32"
      description="Set-point trim per radian of predicted heading error while driving straight"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="K/rad" min="0.0" start="40.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable
      name="trim_max"
      valueReference="33"
      description="Largest trim of one wheel&apos;s set point"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="K" displayUnit="degC" min="0.0" max="300.0" start="12.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable
      name="e_on"
      valueReference="34"
      description="Predicted heading error that starts a turn"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="rad" displayUnit="deg" min="2.2250738585072014e-308" start="0.7"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable
      name="e_off"
      valueReference="35"
      description="Predicted heading error that ends a turn"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable
      name="omega_settle"
      valueReference="36"
      description="A counter-turn waits until the yaw rate is below this"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.15"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable
      name="t_yaw"
      valueReference="37"
      description="Yaw decay time once both wheels are equal"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" min="0.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable
      name="t_brake"
      valueReference="38"
      description="Time to close the open wheel and for it to snap"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable
      name="t_release_min"
      valueReference="39"
      description="Both closed wheels are released only this far (in time) from the waypoint"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" min="0.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable
      name="T_sync"
      valueReference="40"
      description="While releasing, the cooler wheel is held this far below the hotter"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="K" displayUnit="degC" min="0.0" max="300.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable
      name="heat_rate"
      valueReference="41"
      description="Heating rate at the current limit (for the turn-onset latency)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="K/s" min="2.2250738585072014e-308" start="25.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable
      name="tau_cool"
      valueReference="42"
      description="Cooling time constant of a wheel (for the turn-onset latency)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" min="2.2250738585072014e-308" start="8.9"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable
      name="T_amb"
      valueReference="43"
      description="Ambient temperature assumed for the turn-onset latency"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="K" displayUnit="degC" min="200.0" max="350.0" start="288.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable
      name="omega_mismatch"
      valueReference="44"
      description="Yaw rate that contradicts a straight phase estimate; a turn estimate needs at least this, the estimated way"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="2.2250738585072014e-308" start="0.4"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable
      name="t_mismatch"
      valueReference="45"
      description="How long the contradiction must last to heat both wheels closed (knocked to an unknown branch)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" min="2.2250738585072014e-308" start="1.5"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable
      name="t_filter"
      valueReference="46"
      description="Time constant of the yaw-rate filter"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" min="0.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable
      name="k_p"
      valueReference="47"
      description="Proportional gain of the temperature loops, on I^2"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A2/K" min="0.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable
      name="k_i"
      valueReference="48"
      description="Integral gain of the temperature loops"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A2/(K.s)" min="0.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable
      name="t_no_progress"
      valueReference="49"
      description="A waypoint without progress for this long is unreachable"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" min="2.2250738585072014e-308" start="12.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable
      name="progress_min"
      valueReference="50"
      description="Distance improvement that counts as progress"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" min="0.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable
      name="rate_min"
      valueReference="51"
      description="Heating rate below which the current limit is too low (with t_stall)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="K/s" min="0.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable
      name="t_stall"
      valueReference="52"
      description="How long a heating rate below rate_min flags the current as too low"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" min="2.2250738585072014e-308" start="1.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable
      name="t_close_timeout"
      valueReference="53"
      description="Failing to close a wheel within this time flags the current as too low"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" min="2.2250738585072014e-308" start="8.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable
      name="x_wp[1]"
      valueReference="54"
      description="x of waypoint 1 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="16.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable
      name="y_wp[1]"
      valueReference="55"
      description="y of waypoint 1 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable
      name="x_wp[2]"
      valueReference="56"
      description="x of waypoint 2 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="16.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable
      name="y_wp[2]"
      valueReference="57"
      description="y of waypoint 2 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="16.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable
      name="x_wp[3]"
      valueReference="58"
      description="x of waypoint 3 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable
      name="y_wp[3]"
      valueReference="59"
      description="y of waypoint 3 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="16.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable
      name="x_wp[4]"
      valueReference="60"
      description="x of waypoint 4 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable
      name="y_wp[4]"
      valueReference="61"
      description="y of waypoint 4 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable
      name="x_wp[5]"
      valueReference="62"
      description="x of waypoint 5 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable
      name="y_wp[5]"
      valueReference="63"
      description="y of waypoint 5 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable
      name="x_wp[6]"
      valueReference="64"
      description="x of waypoint 6 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable
      name="y_wp[6]"
      valueReference="65"
      description="y of waypoint 6 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable
      name="x_wp[7]"
      valueReference="66"
      description="x of waypoint 7 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable
      name="y_wp[7]"
      valueReference="67"
      description="y of waypoint 7 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable
      name="x_wp[8]"
      valueReference="68"
      description="x of waypoint 8 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable
      name="y_wp[8]"
      valueReference="69"
      description="y of waypoint 8 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable
      name="x_wp[9]"
      valueReference="70"
      description="x of waypoint 9 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable
      name="y_wp[9]"
      valueReference="71"
      description="y of waypoint 9 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable
      name="x_wp[10]"
      valueReference="72"
      description="x of waypoint 10 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable
      name="y_wp[10]"
      valueReference="73"
      description="y of waypoint 10 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable
      name="x_wp[11]"
      valueReference="74"
      description="x of waypoint 11 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable
      name="y_wp[11]"
      valueReference="75"
      description="y of waypoint 11 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable
      name="x_wp[12]"
      valueReference="76"
      description="x of waypoint 12 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable
      name="y_wp[12]"
      valueReference="77"
      description="y of waypoint 12 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable
      name="x_wp[13]"
      valueReference="78"
      description="x of waypoint 13 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable
      name="y_wp[13]"
      valueReference="79"
      description="y of waypoint 13 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable
      name="x_wp[14]"
      valueReference="80"
      description="x of waypoint 14 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable
      name="y_wp[14]"
      valueReference="81"
      description="y of waypoint 14 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable
      name="x_wp[15]"
      valueReference="82"
      description="x of waypoint 15 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable
      name="y_wp[15]"
      valueReference="83"
      description="y of waypoint 15 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable
      name="x_wp[16]"
      valueReference="84"
      description="x of waypoint 16 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable
      name="y_wp[16]"
      valueReference="85"
      description="y of waypoint 16 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable
      name="x_wp[17]"
      valueReference="86"
      description="x of waypoint 17 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable
      name="y_wp[17]"
      valueReference="87"
      description="y of waypoint 17 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable
      name="x_wp[18]"
      valueReference="88"
      description="x of waypoint 18 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable
      name="y_wp[18]"
      valueReference="89"
      description="y of waypoint 18 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable
      name="x_wp[19]"
      valueReference="90"
      description="x of waypoint 19 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable
      name="y_wp[19]"
      valueReference="91"
      description="y of waypoint 19 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable
      name="x_wp[20]"
      valueReference="92"
      description="x of waypoint 20 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable
      name="y_wp[20]"
      valueReference="93"
      description="y of waypoint 20 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable
      name="x_wp[21]"
      valueReference="94"
      description="x of waypoint 21 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable
      name="y_wp[21]"
      valueReference="95"
      description="y of waypoint 21 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable
      name="x_wp[22]"
      valueReference="96"
      description="x of waypoint 22 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable
      name="y_wp[22]"
      valueReference="97"
      description="y of waypoint 22 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable
      name="x_wp[23]"
      valueReference="98"
      description="x of waypoint 23 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable
      name="y_wp[23]"
      valueReference="99"
      description="y of waypoint 23 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable
      name="x_wp[24]"
      valueReference="100"
      description="x of waypoint 24 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable
      name="y_wp[24]"
      valueReference="101"
      description="y of waypoint 24 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable
      name="x_wp[25]"
      valueReference="102"
      description="x of waypoint 25 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable
      name="y_wp[25]"
      valueReference="103"
      description="y of waypoint 25 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable
      name="x_wp[26]"
      valueReference="104"
      description="x of waypoint 26 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable
      name="y_wp[26]"
      valueReference="105"
      description="y of waypoint 26 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable
      name="x_wp[27]"
      valueReference="106"
      description="x of waypoint 27 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable
      name="y_wp[27]"
      valueReference="107"
      description="y of waypoint 27 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable
      name="x_wp[28]"
      valueReference="108"
      description="x of waypoint 28 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable
      name="y_wp[28]"
      valueReference="109"
      description="y of waypoint 28 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable
      name="x_wp[29]"
      valueReference="110"
      description="x of waypoint 29 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable
      name="y_wp[29]"
      valueReference="111"
      description="y of waypoint 29 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable
      name="x_wp[30]"
      valueReference="112"
      description="x of waypoint 30 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable
      name="y_wp[30]"
      valueReference="113"
      description="y of waypoint 30 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable
      name="x_wp[31]"
      valueReference="114"
      description="x of waypoint 31 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable
      name="y_wp[31]"
      valueReference="115"
      description="y of waypoint 31 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable
      name="x_wp[32]"
      valueReference="116"
      description="x of waypoint 32 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable
      name="y_wp[32]"
      valueReference="117"
      description="y of waypoint 32 (of G, floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable
      name="invalid_inputs"
      valueReference="118"
      description="What the FMU does with an input value it cannot use (not finite, outside its range, physically meaningless): refuse the call (an error) or hold the previous value (reported in the log; the 11th hold of the same input in a row is an error)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Enumeration declaredType="InvalidInputs" start="1"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable
      name="t_wrong_way"
      valueReference="119"
      description="How long a turn the other way than estimated, faster than omega_mismatch, must last"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" min="2.2250738585072014e-308" start="0.5"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable
      name="max_steps"
      valueReference="120"
      description="Most internal steps (accepted, rejected or discarded trials of the embedded solver, and time events) one DoStep may take; a step that needs more stops with fmi2Discard at the last accepted point (fmi2LastSuccessfulTime), naming what made it slow"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Integer start="100000"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable
      name="inputs_held"
      valueReference="121"
      description="Input values held so far under invalid_inputs = hold (a value that could not be used, replaced by the input&apos;s previous one): a master can watch it for stale inputs"
      causality="output"
      variability="discrete"
      initial="calculated">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="122" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="122" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
