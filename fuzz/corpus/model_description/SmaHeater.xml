<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table of SmaHeater; do not edit. To regenerate, run the test
     tests/model_description.rs with UPDATE_MODEL_DESCRIPTION=1 set. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="SmaHeater"
  guid="{c531c1f4-4817-eff3-eb32-7c323ade97d7}"
  description="Thermal plant of the SMA springs of the origami-wheel robot: Joule heating, convection and the thermomechanical heat of the Falk springs"
  author="The origami_robot developers"
  version="0.1.0"
  copyright="Copyright 2026 the origami_robot developers"
  license="MIT"
  generationTool="origami_robot 0.1.0"
  generationDateAndTime="2026-12-16T00:00:00Z"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <ModelExchange
    modelIdentifier="SmaHeater"
    completedIntegratorStepNotNeeded="true"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>
  <CoSimulation
    modelIdentifier="SmaHeater"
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
    <SimpleType name="Wiring" description="Electrical connection of the SMA springs of one wheel">
      <Enumeration>
        <Item name="series" value="1" description="One current flows through the springs of a wheel in turn"/>
        <Item name="parallel" value="2" description="The springs of a wheel share the current"/>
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
  <DefaultExperiment startTime="0.0" stopTime="60.0" tolerance="1e-6" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable
      name="I_A"
      valueReference="0"
      description="Heater current of the SMA springs of wheel A (left)"
      causality="input"
      variability="continuous">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable
      name="I_B"
      valueReference="1"
      description="Heater current of the SMA springs of wheel B (right)"
      causality="input"
      variability="continuous">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable
      name="T_amb"
      valueReference="2"
      description="Ambient air temperature"
      causality="input"
      variability="continuous">
      <Real unit="K" displayUnit="degC" min="200.0" max="350.0" start="288.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable
      name="v"
      valueReference="3"
      description="Forward speed of the robot (forced convection; 0 is still air)"
      causality="input"
      variability="continuous">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable
      name="L1_A"
      valueReference="4"
      description="Length of the SMA springs of wheel A (the robot&apos;s output L1_A)"
      causality="input"
      variability="continuous">
      <Real unit="m" min="0.0" max="1.0" start="0.087655"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable
      name="L1_B"
      valueReference="5"
      description="Length of the SMA springs of wheel B (the robot&apos;s output L1_B)"
      causality="input"
      variability="continuous">
      <Real unit="m" min="0.0" max="1.0" start="0.087655"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable
      name="L1_A_dot"
      valueReference="6"
      description="Rate of the length of the SMA springs of wheel A (the robot&apos;s output L1_A_dot)"
      causality="input"
      variability="continuous">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable
      name="L1_B_dot"
      valueReference="7"
      description="Rate of the length of the SMA springs of wheel B (the robot&apos;s output L1_B_dot)"
      causality="input"
      variability="continuous">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable
      name="T_A"
      valueReference="8"
      description="Lumped temperature of the SMA springs of wheel A"
      causality="output"
      variability="continuous"
      initial="exact">
      <Real unit="K" displayUnit="degC" nominal="300.0" start="288.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable
      name="T_B"
      valueReference="9"
      description="Lumped temperature of the SMA springs of wheel B"
      causality="output"
      variability="continuous"
      initial="exact">
      <Real unit="K" displayUnit="degC" nominal="300.0" start="288.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable
      name="der(T_A)"
      valueReference="10"
      description="Heating rate of wheel A"
      causality="local"
      variability="continuous"
      initial="calculated">
      <Real unit="K/s" derivative="9"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable
      name="der(T_B)"
      valueReference="11"
      description="Heating rate of wheel B"
      causality="local"
      variability="continuous"
      initial="calculated">
      <Real unit="K/s" derivative="10"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable
      name="P_el"
      valueReference="12"
      description="Electric power of both heaters"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable
      name="P_el_A"
      valueReference="13"
      description="Electric power I_A^2 R_e of wheel A"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable
      name="P_el_B"
      valueReference="14"
      description="Electric power I_B^2 R_e of wheel B"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable
      name="P_conv_A"
      valueReference="15"
      description="Heat lost to the air by wheel A&apos;s springs"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable
      name="P_conv_B"
      valueReference="16"
      description="Heat lost to the air by wheel B&apos;s springs"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable
      name="Q_tm_A"
      valueReference="17"
      description="Thermomechanical heat released in wheel A&apos;s springs, n T dF/dT du/dt"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable
      name="Q_tm_B"
      valueReference="18"
      description="Thermomechanical heat released in wheel B&apos;s springs, n T dF/dT du/dt"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable
      name="P_mech_A"
      valueReference="19"
      description="Mechanical power into wheel A&apos;s springs, n F du/dt"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable
      name="P_mech_B"
      valueReference="20"
      description="Mechanical power into wheel B&apos;s springs, n F du/dt"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable
      name="R_e_A"
      valueReference="21"
      description="Electric resistance of wheel A&apos;s springs as wired"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="Ohm"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable
      name="R_e_B"
      valueReference="22"
      description="Electric resistance of wheel B&apos;s springs as wired"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="Ohm"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable
      name="xi_austenite_A"
      valueReference="23"
      description="Austenite fraction implied by the temperature of wheel A"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable
      name="xi_austenite_B"
      valueReference="24"
      description="Austenite fraction implied by the temperature of wheel B"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable
      name="h_film"
      valueReference="25"
      description="Convective film coefficient (natural and forced)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="W/(m2.K)"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable
      name="wiring"
      valueReference="26"
      description="Electrical connection of the springs of one wheel"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Enumeration declaredType="Wiring" start="1"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable
      name="rho_e_martensite"
      valueReference="27"
      description="Electrical resistivity of martensite NiTi"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="Ohm.m" min="2.2250738585072014e-308" start="8e-7"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable
      name="rho_e_austenite"
      valueReference="28"
      description="Electrical resistivity of austenite NiTi"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="Ohm.m" min="2.2250738585072014e-308" start="1e-6"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable
      name="density"
      valueReference="29"
      description="Density of NiTi"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="kg/m3" min="2.2250738585072014e-308" start="6450.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable
      name="specific_heat"
      valueReference="30"
      description="Specific heat of NiTi"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="J/(kg.K)" min="2.2250738585072014e-308" start="837.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable
      name="h_natural"
      valueReference="31"
      description="Natural-convection film coefficient of the wire in still air"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="W/(m2.K)" min="2.2250738585072014e-308" start="27.3"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable
      name="air_conductivity"
      valueReference="32"
      description="Thermal conductivity of air at the film temperature"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="W/(m.K)" min="2.2250738585072014e-308" start="0.0274"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable
      name="air_viscosity"
      valueReference="33"
      description="Kinematic viscosity of air at the film temperature"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m2/s" min="2.2250738585072014e-308" start="1.74e-5"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable
      name="air_prandtl"
      valueReference="34"
      description="Prandtl number of air"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="1" min="2.2250738585072014e-308" start="0.705"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable
      name="air_speed_factor"
      valueReference="35"
      description="Air speed across the wires per unit forward speed of the robot"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable
      name="c1"
      valueReference="36"
      description="Falk coefficient c1 of the SMA springs (as the robot&apos;s)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="Pa/K" min="2.2250738585072014e-308" start="5000000.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable
      name="c2"
      valueReference="37"
      description="Falk coefficient c2 of the SMA springs (as the robot&apos;s)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="Pa" min="2.2250738585072014e-308" start="70000000000.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable
      name="c3"
      valueReference="38"
      description="Falk coefficient c3 of the SMA springs (as the robot&apos;s)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="Pa" min="2.2250738585072014e-308" start="7000000000000.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable
      name="T_M"
      valueReference="39"
      description="Martensite temperature of the SMA (as the robot&apos;s)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="K" displayUnit="degC" min="200.0" max="500.0" start="291.4"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable
      name="d_S"
      valueReference="40"
      description="Wire diameter of an SMA spring"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" min="2.2250738585072014e-308" start="0.001"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable
      name="D_S"
      valueReference="41"
      description="Coil diameter of an SMA spring"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" min="2.2250738585072014e-308" start="0.0025"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable
      name="N_S"
      valueReference="42"
      description="Number of active coils of an SMA spring"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="1" min="2.2250738585072014e-308" start="10.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable
      name="n_SMA"
      valueReference="43"
      description="Number of SMA springs around each wheel"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="1" min="2.2250738585072014e-308" start="8.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable
      name="L1_0"
      valueReference="44"
      description="Stress-free length of one SMA spring (as the robot&apos;s)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" min="2.2250738585072014e-308" max="1.0" start="0.087655"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable
      name="C_wheel"
      valueReference="45"
      description="Heat capacity of the SMA springs of one wheel"
      causality="calculatedParameter"
      variability="fixed"
      initial="calculated">
      <Real unit="J/K"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable
      name="wire_length"
      valueReference="46"
      description="Wire length of one SMA spring (pi D_S N_S)"
      causality="calculatedParameter"
      variability="fixed"
      initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable
      name="T_A_austenite"
      valueReference="47"
      description="Austenite temperature of the Falk law"
      causality="calculatedParameter"
      variability="fixed"
      initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable
      name="invalid_inputs"
      valueReference="48"
      description="What the FMU does with an input value it cannot use (not finite, outside its range, physically meaningless): refuse the call (an error) or hold the previous value (reported in the log; the 11th hold of the same input in a row is an error)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Enumeration declaredType="InvalidInputs" start="1"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable
      name="max_steps"
      valueReference="49"
      description="Most internal steps (accepted, rejected or discarded trials of the embedded solver, and time events) one DoStep may take; a step that needs more stops with fmi2Discard at the last accepted point (fmi2LastSuccessfulTime), naming what made it slow"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Integer start="100000"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable
      name="inputs_held"
      valueReference="50"
      description="Input values held so far under invalid_inputs = hold (a value that could not be used, replaced by the input&apos;s previous one): a master can watch it for stale inputs"
      causality="output"
      variability="discrete"
      initial="calculated">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="9" dependencies="9" dependenciesKind="constant"/>
      <Unknown index="10" dependencies="10" dependenciesKind="constant"/>
      <Unknown index="13" dependencies="1 2 9 10" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="14" dependencies="1 9" dependenciesKind="dependent dependent"/>
      <Unknown index="15" dependencies="2 10" dependenciesKind="dependent dependent"/>
      <Unknown index="16" dependencies="3 4 9" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="17" dependencies="3 4 10" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="18" dependencies="5 7 9" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="19" dependencies="6 8 10" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="20" dependencies="5 7 9" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="21" dependencies="6 8 10" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="22" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="23" dependencies="10" dependenciesKind="dependent"/>
      <Unknown index="24" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="25" dependencies="10" dependenciesKind="dependent"/>
      <Unknown index="26" dependencies="4" dependenciesKind="dependent"/>
      <Unknown index="51" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="11" dependencies="1 3 4 5 7 9" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="12" dependencies="2 3 4 6 8 10" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="11" dependencies="1 3 4 5 7 9 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="12" dependencies="2 3 4 6 8 10 27 29 30 31 32 33 34 35 36 37 41 42 43 44 45" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="13" dependencies="1 2 9 10 27 28 29 37 38 39 40 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="14" dependencies="1 9 27 28 29 37 38 39 40 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="15" dependencies="2 10 27 29 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="16" dependencies="3 4 9 32 33 34 35 36 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="17" dependencies="3 4 10 32 33 34 35 36 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="18" dependencies="5 7 9 37 41 42 43 44 45" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="19" dependencies="6 8 10 37 41 42 43 44 45" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="20" dependencies="5 7 9 37 38 39 40 41 42 43 44 45" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="21" dependencies="6 8 10 37 38 39 40 41 42 43 44 45" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="9 27 28 29 37 38 39 40 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="10 27 29 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="9 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="10" dependenciesKind="dependent"/>
      <Unknown index="26" dependencies="4 32 33 34 35 36 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="30 31 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="42 43" dependenciesKind="dependent dependent"/>
      <Unknown index="48" dependencies="37 38 39 40" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
