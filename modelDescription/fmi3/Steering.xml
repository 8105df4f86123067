<?xml version="1.0" encoding="UTF-8"?>
<!-- FMI 3.0, generated from the variable table of Steering; do not edit. To regenerate, run the
     test tests/model_description.rs with UPDATE_MODEL_DESCRIPTION=1 set. -->
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Steering"
  instantiationToken="{460050b8-8bdb-24c8-de89-474df219e683}"
  description="Path-following controller of the origami-wheel robot: steers by heating one wheel&apos;s SMA springs, sampled every T_s, never above T_max"
  author="The origami_robot developers"
  version="0.1.0"
  copyright="Copyright 2026 the origami_robot developers"
  license="MIT"
  generationTool="origami_robot 0.1.0"
  generationDateAndTime="2026-12-16T00:00:00Z"
  variableNamingConvention="structured">
  <ModelExchange
    modelIdentifier="Steering"
    needsCompletedIntegratorStep="true"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="true"
    providesAdjointDerivatives="true"
    providesPerElementDependencies="false"
    providesEvaluateDiscreteStates="false"/>
  <CoSimulation
    modelIdentifier="Steering"
    canHandleVariableCommunicationStepSize="true"
    maxOutputDerivativeOrder="1"
    providesIntermediateUpdate="false"
    mightReturnEarlyFromDoStep="true"
    canReturnEarlyAfterIntermediateUpdate="false"
    hasEventMode="false"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="true"
    providesAdjointDerivatives="true"
    providesPerElementDependencies="false"
    providesEvaluateDiscreteStates="false"/>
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
    <EnumerationType name="InvalidInputs" description="What the FMU does with an input value it cannot use">
      <Item name="refuse" value="1" description="The call is an error and changes nothing"/>
      <Item name="hold" value="2" description="The input keeps its previous value, reported in the log (at most 10 times in a row)"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes and other events of the FMU"/>
    <Category name="logStatusWarning" description="Messages returned with fmi3Warning"/>
    <Category name="logStatusDiscard" description="Messages returned with fmi3Discard (state outside the model&apos;s domain)"/>
    <Category name="logStatusError" description="Messages returned with fmi3Error (wrong use, invalid values)"/>
    <Category name="logStatusFatal" description="Messages returned with fmi3Fatal (internal failure)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="40.0" tolerance="1e-6" stepSize="0.05"/>
  <ModelVariables>
    <Float64
      name="time"
      valueReference="122"
      description="Simulation time (the independent variable)"
      causality="independent"
      variability="continuous"
      unit="s"/>
    <Float64
      name="x_G"
      valueReference="0"
      description="x position of the robot&apos;s axle midpoint G"
      causality="input"
      variability="continuous"
      unit="m"
      start="0.0"/>
    <Float64
      name="y_G"
      valueReference="1"
      description="y position of the robot&apos;s axle midpoint G"
      causality="input"
      variability="continuous"
      unit="m"
      start="0.0"/>
    <Float64
      name="Phi"
      valueReference="2"
      description="Heading of the robot (counter-clockwise, unwrapped)"
      causality="input"
      variability="continuous"
      unit="rad"
      displayUnit="deg"
      start="0.0"/>
    <Float64
      name="T_A"
      valueReference="3"
      description="SMA temperature of wheel A (left)"
      causality="input"
      variability="continuous"
      unit="K"
      displayUnit="degC"
      min="200.0"
      max="500.0"
      start="288.0"/>
    <Float64
      name="T_B"
      valueReference="4"
      description="SMA temperature of wheel B (right)"
      causality="input"
      variability="continuous"
      unit="K"
      displayUnit="degC"
      min="200.0"
      max="500.0"
      start="288.0"/>
    <Float64
      name="I_A"
      valueReference="5"
      description="Heater current of wheel A (held between samples)"
      causality="output"
      variability="discrete"
      initial="calculated"
      unit="A"/>
    <Float64
      name="I_B"
      valueReference="6"
      description="Heater current of wheel B (held between samples)"
      causality="output"
      variability="discrete"
      initial="calculated"
      unit="A"/>
    <Float64
      name="waypoint"
      valueReference="7"
      description="Index of the waypoint steered to (0-based; n_wp when all are passed)"
      causality="output"
      variability="discrete"
      initial="calculated"
      unit="1"/>
    <Float64
      name="mode"
      valueReference="8"
      description="0 straight, 1 turning left, 2 turning right, 3 releasing both wheels, 4 fault (current too low), 5 done"
      causality="output"
      variability="discrete"
      initial="calculated"
      unit="1"/>
    <Float64
      name="unreachable"
      valueReference="9"
      description="1 while the last waypoint given up as unreachable is flagged, else 0"
      causality="output"
      variability="discrete"
      initial="calculated"
      unit="1"/>
    <Float64
      name="n_unreachable"
      valueReference="10"
      description="Number of waypoints given up as unreachable"
      causality="output"
      variability="discrete"
      initial="calculated"
      unit="1"/>
    <Float64
      name="current_too_low"
      valueReference="11"
      description="1 if the current limit cannot close a wheel (both currents are then off), else 0"
      causality="output"
      variability="discrete"
      initial="calculated"
      unit="1"/>
    <Float64
      name="saturated"
      valueReference="12"
      description="1 if a heater current is at its limit I_max, else 0"
      causality="output"
      variability="discrete"
      initial="calculated"
      unit="1"/>
    <Float64
      name="guard"
      valueReference="13"
      description="1 if a current was cut by the T_max guard, else 0"
      causality="output"
      variability="discrete"
      initial="calculated"
      unit="1"/>
    <Float64
      name="heading_error"
      valueReference="14"
      description="Heading error to the look-ahead point"
      causality="output"
      variability="discrete"
      initial="calculated"
      unit="rad"
      displayUnit="deg"/>
    <Float64
      name="predicted_error"
      valueReference="15"
      description="Heading error predicted from the yaw rate (what the turn decision uses)"
      causality="output"
      variability="discrete"
      initial="calculated"
      unit="rad"
      displayUnit="deg"/>
    <Float64
      name="yaw_rate"
      valueReference="16"
      description="Filtered yaw rate"
      causality="output"
      variability="discrete"
      initial="calculated"
      unit="rad/s"
      displayUnit="deg/s"/>
    <Float64
      name="T_s"
      valueReference="17"
      description="Sample period"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="s"
      min="0.001"
      max="1.0"
      start="0.05"/>
    <Int32
      name="n_wp"
      valueReference="18"
      description="Number of waypoints in use (1 .. 32)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      start="4"/>
    <Float64
      name="r_accept"
      valueReference="19"
      description="A waypoint counts as reached within this distance"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="2.2250738585072014e-308"
      start="1.0"/>
    <Float64
      name="r_pass"
      valueReference="20"
      description="A waypoint behind the robot within this distance counts as passed"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="2.2250738585072014e-308"
      start="2.0"/>
    <Float64
      name="t_lead"
      valueReference="21"
      description="Extra lead of the switch to the next waypoint"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="s"
      min="0.0"
      start="0.0"/>
    <Float64
      name="lookahead"
      valueReference="22"
      description="Look-ahead distance along the segment"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="0.0"
      start="6.0"/>
    <Float64
      name="I_max"
      valueReference="23"
      description="Current limit of each heater"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="A"
      min="0.0"
      start="10.0"/>
    <Float64
      name="T_max"
      valueReference="24"
      description="Highest SMA temperature ever allowed (overheating degrades NiTi)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="K"
      displayUnit="degC"
      min="200.0"
      max="500.0"
      start="363.0"/>
    <Float64
      name="T_guard"
      valueReference="25"
      description="The current is cut when T &gt;= T_max - T_guard"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="K"
      displayUnit="degC"
      min="0.0"
      max="300.0"
      start="5.0"/>
    <Float64
      name="T_close"
      valueReference="26"
      description="Temperature above which an open wheel snaps closed"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="K"
      displayUnit="degC"
      min="200.0"
      max="500.0"
      start="343.5"/>
    <Float64
      name="T_open"
      valueReference="27"
      description="Temperature below which a closed wheel reopens"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="K"
      displayUnit="degC"
      min="200.0"
      max="500.0"
      start="317.5"/>
    <Float64
      name="T_confirm"
      valueReference="28"
      description="Margin past T_close / T_open that confirms a phase change"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="K"
      displayUnit="degC"
      min="0.0"
      max="300.0"
      start="3.0"/>
    <Float64
      name="T_heat"
      valueReference="29"
      description="Set point while closing a wheel"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="K"
      displayUnit="degC"
      min="200.0"
      max="500.0"
      start="349.0"/>
    <Float64
      name="T_hold"
      valueReference="30"
      description="Set point holding a closed wheel"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="K"
      displayUnit="degC"
      min="200.0"
      max="500.0"
      start="322.5"/>
    <Float64
      name="T_ready"
      valueReference="31"
      description="Set point holding an open wheel ready to close"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="K"
      displayUnit="degC"
      min="200.0"
      max="500.0"
      start="325.0"/>
    <Float64
      name="k_trim"
      valueReference="32"
      description="Set-point trim per radian of predicted heading error while driving straight"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="K/rad"
      min="0.0"
      start="40.0"/>
    <Float64
      name="trim_max"
      valueReference="33"
      description="Largest trim of one wheel&apos;s set point"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="K"
      displayUnit="degC"
      min="0.0"
      max="300.0"
      start="12.0"/>
    <Float64
      name="e_on"
      valueReference="34"
      description="Predicted heading error that starts a turn"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="rad"
      displayUnit="deg"
      min="2.2250738585072014e-308"
      start="0.7"/>
    <Float64
      name="e_off"
      valueReference="35"
      description="Predicted heading error that ends a turn"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="rad"
      displayUnit="deg"
      min="0.0"
      start="0.05"/>
    <Float64
      name="omega_settle"
      valueReference="36"
      description="A counter-turn waits until the yaw rate is below this"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="rad/s"
      displayUnit="deg/s"
      min="0.0"
      start="0.15"/>
    <Float64
      name="t_yaw"
      valueReference="37"
      description="Yaw decay time once both wheels are equal"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="s"
      min="0.0"
      start="0.8"/>
    <Float64
      name="t_brake"
      valueReference="38"
      description="Time to close the open wheel and for it to snap"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="s"
      min="0.0"
      start="1.0"/>
    <Float64
      name="t_release_min"
      valueReference="39"
      description="Both closed wheels are released only this far (in time) from the waypoint"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="s"
      min="0.0"
      start="10.0"/>
    <Float64
      name="T_sync"
      valueReference="40"
      description="While releasing, the cooler wheel is held this far below the hotter"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="K"
      displayUnit="degC"
      min="0.0"
      max="300.0"
      start="0.3"/>
    <Float64
      name="heat_rate"
      valueReference="41"
      description="Heating rate at the current limit (for the turn-onset latency)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="K/s"
      min="2.2250738585072014e-308"
      start="25.0"/>
    <Float64
      name="tau_cool"
      valueReference="42"
      description="Cooling time constant of a wheel (for the turn-onset latency)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="s"
      min="2.2250738585072014e-308"
      start="8.9"/>
    <Float64
      name="T_amb"
      valueReference="43"
      description="Ambient temperature assumed for the turn-onset latency"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="K"
      displayUnit="degC"
      min="200.0"
      max="350.0"
      start="288.0"/>
    <Float64
      name="omega_mismatch"
      valueReference="44"
      description="Yaw rate that contradicts a straight phase estimate; a turn estimate needs at least this, the estimated way"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="rad/s"
      displayUnit="deg/s"
      min="2.2250738585072014e-308"
      start="0.4"/>
    <Float64
      name="t_mismatch"
      valueReference="45"
      description="How long the contradiction must last to heat both wheels closed (knocked to an unknown branch)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="s"
      min="2.2250738585072014e-308"
      start="1.5"/>
    <Float64
      name="t_filter"
      valueReference="46"
      description="Time constant of the yaw-rate filter"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="s"
      min="0.0"
      start="0.1"/>
    <Float64
      name="k_p"
      valueReference="47"
      description="Proportional gain of the temperature loops, on I^2"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="A2/K"
      min="0.0"
      start="20.0"/>
    <Float64
      name="k_i"
      valueReference="48"
      description="Integral gain of the temperature loops"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="A2/(K.s)"
      min="0.0"
      start="4.0"/>
    <Float64
      name="t_no_progress"
      valueReference="49"
      description="A waypoint without progress for this long is unreachable"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="s"
      min="2.2250738585072014e-308"
      start="12.0"/>
    <Float64
      name="progress_min"
      valueReference="50"
      description="Distance improvement that counts as progress"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="0.0"
      start="0.2"/>
    <Float64
      name="rate_min"
      valueReference="51"
      description="Heating rate below which the current limit is too low (with t_stall)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="K/s"
      min="0.0"
      start="0.5"/>
    <Float64
      name="t_stall"
      valueReference="52"
      description="How long a heating rate below rate_min flags the current as too low"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="s"
      min="2.2250738585072014e-308"
      start="1.0"/>
    <Float64
      name="t_close_timeout"
      valueReference="53"
      description="Failing to close a wheel within this time flags the current as too low"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="s"
      min="2.2250738585072014e-308"
      start="8.0"/>
    <Float64
      name="x_wp"
      valueReference="54"
      description="x of the waypoints (of G, floor frame); the first n_wp are used"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      start="16.0 16.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="32"/>
    </Float64>
    <Float64
      name="y_wp"
      valueReference="55"
      description="y of the waypoints (of G, floor frame); the first n_wp are used"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      start="0.0 16.0 16.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="32"/>
    </Float64>
    <Enumeration
      name="invalid_inputs"
      valueReference="118"
      description="What the FMU does with an input value it cannot use (not finite, outside its range, physically meaningless): refuse the call (an error) or hold the previous value (reported in the log; the 11th hold of the same input in a row is an error)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      declaredType="InvalidInputs"
      start="1"/>
    <Float64
      name="t_wrong_way"
      valueReference="119"
      description="How long a turn the other way than estimated, faster than omega_mismatch, must last"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="s"
      min="2.2250738585072014e-308"
      start="0.5"/>
    <Int32
      name="max_steps"
      valueReference="120"
      description="Most internal steps (accepted, rejected or discarded trials of the embedded solver, and time events) one DoStep may take; a step that needs more stops with fmi2Discard at the last accepted point (fmi2LastSuccessfulTime), naming what made it slow"
      causality="parameter"
      variability="fixed"
      initial="exact"
      start="100000"/>
    <Int32
      name="inputs_held"
      valueReference="121"
      description="Input values held so far under invalid_inputs = hold (a value that could not be used, replaced by the input&apos;s previous one): a master can watch it for stale inputs"
      causality="output"
      variability="discrete"
      initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="5"/>
    <Output valueReference="6"/>
    <Output valueReference="7"/>
    <Output valueReference="8"/>
    <Output valueReference="9"/>
    <Output valueReference="10"/>
    <Output valueReference="11"/>
    <Output valueReference="12"/>
    <Output valueReference="13"/>
    <Output valueReference="14"/>
    <Output valueReference="15"/>
    <Output valueReference="16"/>
    <Output valueReference="121" dependencies=""/>
    <InitialUnknown valueReference="5" dependencies=""/>
    <InitialUnknown valueReference="6" dependencies=""/>
    <InitialUnknown valueReference="7" dependencies=""/>
    <InitialUnknown valueReference="8" dependencies=""/>
    <InitialUnknown valueReference="9" dependencies=""/>
    <InitialUnknown valueReference="10" dependencies=""/>
    <InitialUnknown valueReference="11" dependencies=""/>
    <InitialUnknown valueReference="12" dependencies=""/>
    <InitialUnknown valueReference="13" dependencies=""/>
    <InitialUnknown valueReference="14" dependencies=""/>
    <InitialUnknown valueReference="15" dependencies=""/>
    <InitialUnknown valueReference="16" dependencies=""/>
    <InitialUnknown valueReference="121" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
