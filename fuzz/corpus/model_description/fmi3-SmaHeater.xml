<?xml version="1.0" encoding="UTF-8"?>
<!-- FMI 3.0, generated from the variable table of SmaHeater; do not edit. To regenerate, run the
     test tests/model_description.rs with UPDATE_MODEL_DESCRIPTION=1 set. -->
<fmiModelDescription
  fmiVersion="3.0"
  modelName="SmaHeater"
  instantiationToken="{8f4c5b4c-cccf-418f-7ca8-a50e40826601}"
  description="Thermal plant of the SMA springs of the origami-wheel robot: Joule heating, convection and the thermomechanical heat of the Falk springs"
  author="The origami_robot developers"
  version="0.1.0"
  copyright="Copyright 2026 the origami_robot developers"
  license="MIT"
  generationTool="origami_robot 0.1.0"
  generationDateAndTime="2026-12-16T00:00:00Z"
  variableNamingConvention="structured">
  <ModelExchange
    modelIdentifier="SmaHeater"
    needsCompletedIntegratorStep="false"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="true"
    providesAdjointDerivatives="true"
    providesPerElementDependencies="false"
    providesEvaluateDiscreteStates="false"/>
  <CoSimulation
    modelIdentifier="SmaHeater"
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
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" offset="-273.15"/>
    </Unit>
    <Unit name="K/s">
      <BaseUnit s="-1" K="1"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="Ohm">
      <BaseUnit kg="1" m="2" s="-3" A="-2"/>
    </Unit>
    <Unit name="Ohm.m">
      <BaseUnit kg="1" m="3" s="-3" A="-2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="J/(kg.K)">
      <BaseUnit m="2" s="-2" K="-1"/>
    </Unit>
    <Unit name="J/K">
      <BaseUnit kg="1" m="2" s="-2" K="-1"/>
    </Unit>
    <Unit name="W/(m2.K)">
      <BaseUnit kg="1" s="-3" K="-1"/>
    </Unit>
    <Unit name="W/(m.K)">
      <BaseUnit kg="1" m="1" s="-3" K="-1"/>
    </Unit>
    <Unit name="m2/s">
      <BaseUnit m="2" s="-1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="Pa/K">
      <BaseUnit kg="1" m="-1" s="-2" K="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="Wiring" description="Electrical connection of the SMA springs of one wheel">
      <Item name="series" value="1" description="One current flows through the springs of a wheel in turn"/>
      <Item name="parallel" value="2" description="The springs of a wheel share the current"/>
    </EnumerationType>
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
  <DefaultExperiment startTime="0.0" stopTime="60.0" tolerance="1e-6" stepSize="0.01"/>
  <ModelVariables>
    <Float64
      name="time"
      valueReference="51"
      description="Simulation time (the independent variable)"
      causality="independent"
      variability="continuous"/>
    <Float64
      name="I_A"
      valueReference="0"
      description="Heater current of the SMA springs of wheel A (left)"
      causality="input"
      variability="continuous"
      unit="A"
      min="-100.0"
      max="100.0"
      start="0.0"/>
    <Float64
      name="I_B"
      valueReference="1"
      description="Heater current of the SMA springs of wheel B (right)"
      causality="input"
      variability="continuous"
      unit="A"
      min="-100.0"
      max="100.0"
      start="0.0"/>
    <Float64
      name="T_amb"
      valueReference="2"
      description="Ambient air temperature"
      causality="input"
      variability="continuous"
      unit="K"
      displayUnit="degC"
      min="200.0"
      max="350.0"
      start="288.0"/>
    <Float64
      name="v"
      valueReference="3"
      description="Forward speed of the robot (forced convection; 0 is still air)"
      causality="input"
      variability="continuous"
      unit="m/s"
      min="-100.0"
      max="100.0"
      start="0.0"/>
    <Float64
      name="L1_A"
      valueReference="4"
      description="Length of the SMA springs of wheel A (the robot&apos;s output L1_A)"
      causality="input"
      variability="continuous"
      unit="m"
      min="0.0"
      max="1.0"
      start="0.087655"/>
    <Float64
      name="L1_B"
      valueReference="5"
      description="Length of the SMA springs of wheel B (the robot&apos;s output L1_B)"
      causality="input"
      variability="continuous"
      unit="m"
      min="0.0"
      max="1.0"
      start="0.087655"/>
    <Float64
      name="L1_A_dot"
      valueReference="6"
      description="Rate of the length of the SMA springs of wheel A (the robot&apos;s output L1_A_dot)"
      causality="input"
      variability="continuous"
      unit="m/s"
      min="-100.0"
      max="100.0"
      start="0.0"/>
    <Float64
      name="L1_B_dot"
      valueReference="7"
      description="Rate of the length of the SMA springs of wheel B (the robot&apos;s output L1_B_dot)"
      causality="input"
      variability="continuous"
      unit="m/s"
      min="-100.0"
      max="100.0"
      start="0.0"/>
    <Float64
      name="T_A"
      valueReference="8"
      description="Lumped temperature of the SMA springs of wheel A"
      causality="output"
      variability="continuous"
      initial="exact"
      unit="K"
      displayUnit="degC"
      nominal="300.0"
      start="288.0"/>
    <Float64
      name="T_B"
      valueReference="9"
      description="Lumped temperature of the SMA springs of wheel B"
      causality="output"
      variability="continuous"
      initial="exact"
      unit="K"
      displayUnit="degC"
      nominal="300.0"
      start="288.0"/>
    <Float64
      name="der(T_A)"
      valueReference="10"
      description="Heating rate of wheel A"
      causality="local"
      variability="continuous"
      initial="calculated"
      unit="K/s"
      derivative="8"/>
    <Float64
      name="der(T_B)"
      valueReference="11"
      description="Heating rate of wheel B"
      causality="local"
      variability="continuous"
      initial="calculated"
      unit="K/s"
      derivative="9"/>
    <Float64
      name="P_el"
      valueReference="12"
      description="Electric power of both heaters"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="W"/>
    <Float64
      name="P_el_A"
      valueReference="13"
      description="Electric power I_A^2 R_e of wheel A"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="W"/>
    <Float64
      name="P_el_B"
      valueReference="14"
      description="Electric power I_B^2 R_e of wheel B"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="W"/>
    <Float64
      name="P_conv_A"
      valueReference="15"
      description="Heat lost to the air by wheel A&apos;s springs"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="W"/>
    <Float64
      name="P_conv_B"
      valueReference="16"
      description="Heat lost to the air by wheel B&apos;s springs"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="W"/>
    <Float64
      name="Q_tm_A"
      valueReference="17"
      description="Thermomechanical heat released in wheel A&apos;s springs, n T dF/dT du/dt"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="W"/>
    <Float64
      name="Q_tm_B"
      valueReference="18"
      description="Thermomechanical heat released in wheel B&apos;s springs, n T dF/dT du/dt"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="W"/>
    <Float64
      name="P_mech_A"
      valueReference="19"
      description="Mechanical power into wheel A&apos;s springs, n F du/dt"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="W"/>
    <Float64
      name="P_mech_B"
      valueReference="20"
      description="Mechanical power into wheel B&apos;s springs, n F du/dt"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="W"/>
    <Float64
      name="R_e_A"
      valueReference="21"
      description="Electric resistance of wheel A&apos;s springs as wired"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="Ohm"/>
    <Float64
      name="R_e_B"
      valueReference="22"
      description="Electric resistance of wheel B&apos;s springs as wired"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="Ohm"/>
    <Float64
      name="xi_austenite_A"
      valueReference="23"
      description="Austenite fraction implied by the temperature of wheel A"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="1"/>
    <Float64
      name="xi_austenite_B"
      valueReference="24"
      description="Austenite fraction implied by the temperature of wheel B"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="1"/>
    <Float64
      name="h_film"
      valueReference="25"
      description="Convective film coefficient (natural and forced)"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="W/(m2.K)"/>
    <Enumeration
      name="wiring"
      valueReference="26"
      description="Electrical connection of the springs of one wheel"
      causality="parameter"
      variability="fixed"
      initial="exact"
      declaredType="Wiring"
      start="1"/>
    <Float64
      name="rho_e_martensite"
      valueReference="27"
      description="Electrical resistivity of martensite NiTi"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="Ohm.m"
      min="2.2250738585072014e-308"
      start="8e-7"/>
    <Float64
      name="rho_e_austenite"
      valueReference="28"
      description="Electrical resistivity of austenite NiTi"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="Ohm.m"
      min="2.2250738585072014e-308"
      start="1e-6"/>
    <Float64
      name="density"
      valueReference="29"
      description="Density of NiTi"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="kg/m3"
      min="2.2250738585072014e-308"
      start="6450.0"/>
    <Float64
      name="specific_heat"
      valueReference="30"
      description="Specific heat of NiTi"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="J/(kg.K)"
      min="2.2250738585072014e-308"
      start="837.0"/>
    <Float64
      name="h_natural"
      valueReference="31"
      description="Natural-convection film coefficient of the wire in still air"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="W/(m2.K)"
      min="2.2250738585072014e-308"
      start="27.3"/>
    <Float64
      name="air_conductivity"
      valueReference="32"
      description="Thermal conductivity of air at the film temperature"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="W/(m.K)"
      min="2.2250738585072014e-308"
      start="0.0274"/>
    <Float64
      name="air_viscosity"
      valueReference="33"
      description="Kinematic viscosity of air at the film temperature"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m2/s"
      min="2.2250738585072014e-308"
      start="1.74e-5"/>
    <Float64
      name="air_prandtl"
      valueReference="34"
      description="Prandtl number of air"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="1"
      min="2.2250738585072014e-308"
      start="0.705"/>
    <Float64
      name="air_speed_factor"
      valueReference="35"
      description="Air speed across the wires per unit forward speed of the robot"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="1"
      min="0.0"
      start="1.0"/>
    <Float64
      name="c1"
      valueReference="36"
      description="Falk coefficient c1 of the SMA springs (as the robot&apos;s)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="Pa/K"
      min="2.2250738585072014e-308"
      start="5000000.0"/>
    <Float64
      name="c2"
      valueReference="37"
      description="Falk coefficient c2 of the SMA springs (as the robot&apos;s)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="Pa"
      min="2.2250738585072014e-308"
      start="70000000000.0"/>
    <Float64
      name="c3"
      valueReference="38"
      description="Falk coefficient c3 of the SMA springs (as the robot&apos;s)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="Pa"
      min="2.2250738585072014e-308"
      start="7000000000000.0"/>
    <Float64
      name="T_M"
      valueReference="39"
      description="Martensite temperature of the SMA (as the robot&apos;s)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="K"
      displayUnit="degC"
      min="200.0"
      max="500.0"
      start="291.4"/>
    <Float64
      name="d_S"
      valueReference="40"
      description="Wire diameter of an SMA spring"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="2.2250738585072014e-308"
      start="0.001"/>
    <Float64
      name="D_S"
      valueReference="41"
      description="Coil diameter of an SMA spring"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="2.2250738585072014e-308"
      start="0.0025"/>
    <Float64
      name="N_S"
      valueReference="42"
      description="Number of active coils of an SMA spring"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="1"
      min="2.2250738585072014e-308"
      start="10.0"/>
    <Float64
      name="n_SMA"
      valueReference="43"
      description="Number of SMA springs around each wheel"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="1"
      min="2.2250738585072014e-308"
      start="8.0"/>
    <Float64
      name="L1_0"
      valueReference="44"
      description="Stress-free length of one SMA spring (as the robot&apos;s)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      min="2.2250738585072014e-308"
      max="1.0"
      start="0.087655"/>
    <Float64
      name="C_wheel"
      valueReference="45"
      description="Heat capacity of the SMA springs of one wheel"
      causality="calculatedParameter"
      variability="fixed"
      initial="calculated"
      unit="J/K"/>
    <Float64
      name="wire_length"
      valueReference="46"
      description="Wire length of one SMA spring (pi D_S N_S)"
      causality="calculatedParameter"
      variability="fixed"
      initial="calculated"
      unit="m"/>
    <Float64
      name="T_A_austenite"
      valueReference="47"
      description="Austenite temperature of the Falk law"
      causality="calculatedParameter"
      variability="fixed"
      initial="calculated"
      unit="K"
      displayUnit="degC"/>
    <Enumeration
      name="invalid_inputs"
      valueReference="48"
      description="What the FMU does with an input value it cannot use (not finite, outside its range, physically meaningless): refuse the call (an error) or hold the previous value (reported in the log; the 11th hold of the same input in a row is an error)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      declaredType="InvalidInputs"
      start="1"/>
    <Int32
      name="max_steps"
      valueReference="49"
      description="Most internal steps (accepted, rejected or discarded trials of the embedded solver, and time events) one DoStep may take; a step that needs more stops with fmi2Discard at the last accepted point (fmi2LastSuccessfulTime), naming what made it slow"
      causality="parameter"
      variability="fixed"
      initial="exact"
      start="100000"/>
    <Int32
      name="inputs_held"
      valueReference="50"
      description="Input values held so far under invalid_inputs = hold (a value that could not be used, replaced by the input&apos;s previous one): a master can watch it for stale inputs"
      causality="output"
      variability="discrete"
      initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="8" dependencies="8" dependenciesKind="constant"/>
    <Output valueReference="9" dependencies="9" dependenciesKind="constant"/>
    <Output valueReference="12" dependencies="0 1 8 9" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="13" dependencies="0 8" dependenciesKind="dependent dependent"/>
    <Output valueReference="14" dependencies="1 9" dependenciesKind="dependent dependent"/>
    <Output valueReference="15" dependencies="2 3 8" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="16" dependencies="2 3 9" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="17" dependencies="4 6 8" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="18" dependencies="5 7 9" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="19" dependencies="4 6 8" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="20" dependencies="5 7 9" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="21" dependencies="8" dependenciesKind="dependent"/>
    <Output valueReference="22" dependencies="9" dependenciesKind="dependent"/>
    <Output valueReference="23" dependencies="8" dependenciesKind="dependent"/>
    <Output valueReference="24" dependencies="9" dependenciesKind="dependent"/>
    <Output valueReference="25" dependencies="3" dependenciesKind="dependent"/>
    <Output valueReference="50" dependencies=""/>
    <ContinuousStateDerivative valueReference="10" dependencies="0 2 3 4 6 8" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="11" dependencies="1 2 3 5 7 9" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="10" dependencies="0 2 3 4 6 8 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="11" dependencies="1 2 3 5 7 9 26 28 29 30 31 32 33 34 35 36 40 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="12" dependencies="0 1 8 9 26 27 28 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="13" dependencies="0 8 26 27 28 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="14" dependencies="1 9 26 28 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="15" dependencies="2 3 8 31 32 33 34 35 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="16" dependencies="2 3 9 31 32 33 34 35 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="17" dependencies="4 6 8 36 40 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="18" dependencies="5 7 9 36 40 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="19" dependencies="4 6 8 36 37 38 39 40 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="20" dependencies="5 7 9 36 37 38 39 40 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="21" dependencies="8 26 27 28 36 37 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="22" dependencies="9 26 28 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="23" dependencies="8 36 37 38 39" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="24" dependencies="9" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="25" dependencies="3 31 32 33 34 35 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="45" dependencies="29 30 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="46" dependencies="41 42" dependenciesKind="dependent dependent"/>
    <InitialUnknown valueReference="47" dependencies="36 37 38 39" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="50" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
