<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table of CurrentProfile; do not edit. To regenerate, run the test
     tests/model_description.rs with UPDATE_MODEL_DESCRIPTION=1 set. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="CurrentProfile"
  guid="{4c17b799-e810-9c7c-4ad4-a6f169b96aeb}"
  description="Heater currents of the origami-wheel robot as a piecewise-linear profile of time (default: the Fig. 11 manoeuvre driven through the SMA heater)"
  author="The origami_robot developers"
  version="0.1.0"
  copyright="Copyright 2026 the origami_robot developers"
  license="MIT"
  generationTool="origami_robot 0.1.0"
  generationDateAndTime="2026-12-24T00:00:00Z"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <ModelExchange
    modelIdentifier="CurrentProfile"
    completedIntegratorStepNotNeeded="true"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>
  <CoSimulation
    modelIdentifier="CurrentProfile"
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
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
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
  <DefaultExperiment startTime="0.0" stopTime="30.0" tolerance="1e-6" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable
      name="I_A"
      valueReference="0"
      description="Heater current of wheel A (left)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable
      name="I_B"
      valueReference="1"
      description="Heater current of wheel B (right)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable
      name="n_points"
      valueReference="2"
      description="Number of points of the profile used (at most 32)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Integer start="18"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable
      name="t_pt[1]"
      valueReference="3"
      description="Time of point 1"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable
      name="I_A_pt[1]"
      valueReference="4"
      description="Current I_A at point 1"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable
      name="I_B_pt[1]"
      valueReference="5"
      description="Current I_B at point 1"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable
      name="t_pt[2]"
      valueReference="6"
      description="Time of point 2"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="2.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable
      name="I_A_pt[2]"
      valueReference="7"
      description="Current I_A at point 2"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable
      name="I_B_pt[2]"
      valueReference="8"
      description="Current I_B at point 2"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable
      name="t_pt[3]"
      valueReference="9"
      description="Time of point 3"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="2.1"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable
      name="I_A_pt[3]"
      valueReference="10"
      description="Current I_A at point 3"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="12.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable
      name="I_B_pt[3]"
      valueReference="11"
      description="Current I_B at point 3"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable
      name="t_pt[4]"
      valueReference="12"
      description="Time of point 4"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="3.6"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable
      name="I_A_pt[4]"
      valueReference="13"
      description="Current I_A at point 4"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="12.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable
      name="I_B_pt[4]"
      valueReference="14"
      description="Current I_B at point 4"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable
      name="t_pt[5]"
      valueReference="15"
      description="Time of point 5"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="3.7"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable
      name="I_A_pt[5]"
      valueReference="16"
      description="Current I_A at point 5"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable
      name="I_B_pt[5]"
      valueReference="17"
      description="Current I_B at point 5"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable
      name="t_pt[6]"
      valueReference="18"
      description="Time of point 6"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="6.2"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable
      name="I_A_pt[6]"
      valueReference="19"
      description="Current I_A at point 6"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable
      name="I_B_pt[6]"
      valueReference="20"
      description="Current I_B at point 6"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable
      name="t_pt[7]"
      valueReference="21"
      description="Time of point 7"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="6.3"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable
      name="I_A_pt[7]"
      valueReference="22"
      description="Current I_A at point 7"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable
      name="I_B_pt[7]"
      valueReference="23"
      description="Current I_B at point 7"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="12.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable
      name="t_pt[8]"
      valueReference="24"
      description="Time of point 8"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="7.8"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable
      name="I_A_pt[8]"
      valueReference="25"
      description="Current I_A at point 8"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable
      name="I_B_pt[8]"
      valueReference="26"
      description="Current I_B at point 8"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="12.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable
      name="t_pt[9]"
      valueReference="27"
      description="Time of point 9"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="7.9"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable
      name="I_A_pt[9]"
      valueReference="28"
      description="Current I_A at point 9"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable
      name="I_B_pt[9]"
      valueReference="29"
      description="Current I_B at point 9"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable
      name="t_pt[10]"
      valueReference="30"
      description="Time of point 10"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="9.8"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable
      name="I_A_pt[10]"
      valueReference="31"
      description="Current I_A at point 10"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable
      name="I_B_pt[10]"
      valueReference="32"
      description="Current I_B at point 10"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable
      name="t_pt[11]"
      valueReference="33"
      description="Time of point 11"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="9.9"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable
      name="I_A_pt[11]"
      valueReference="34"
      description="Current I_A at point 11"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable
      name="I_B_pt[11]"
      valueReference="35"
      description="Current I_B at point 11"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable
      name="t_pt[12]"
      valueReference="36"
      description="Time of point 12"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="19.5"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable
      name="I_A_pt[12]"
      valueReference="37"
      description="Current I_A at point 12"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable
      name="I_B_pt[12]"
      valueReference="38"
      description="Current I_B at point 12"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable
      name="t_pt[13]"
      valueReference="39"
      description="Time of point 13"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="19.6"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable
      name="I_A_pt[13]"
      valueReference="40"
      description="Current I_A at point 13"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="12.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable
      name="I_B_pt[13]"
      valueReference="41"
      description="Current I_B at point 13"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable
      name="t_pt[14]"
      valueReference="42"
      description="Time of point 14"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="20.8"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable
      name="I_A_pt[14]"
      valueReference="43"
      description="Current I_A at point 14"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="12.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable
      name="I_B_pt[14]"
      valueReference="44"
      description="Current I_B at point 14"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable
      name="t_pt[15]"
      valueReference="45"
      description="Time of point 15"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="20.9"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable
      name="I_A_pt[15]"
      valueReference="46"
      description="Current I_A at point 15"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable
      name="I_B_pt[15]"
      valueReference="47"
      description="Current I_B at point 15"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable
      name="t_pt[16]"
      valueReference="48"
      description="Time of point 16"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="23.6"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable
      name="I_A_pt[16]"
      valueReference="49"
      description="Current I_A at point 16"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable
      name="I_B_pt[16]"
      valueReference="50"
      description="Current I_B at point 16"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable
      name="t_pt[17]"
      valueReference="51"
      description="Time of point 17"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="23.7"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable
      name="I_A_pt[17]"
      valueReference="52"
      description="Current I_A at point 17"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable
      name="I_B_pt[17]"
      valueReference="53"
      description="Current I_B at point 17"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable
      name="t_pt[18]"
      valueReference="54"
      description="Time of point 18"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="30.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable
      name="I_A_pt[18]"
      valueReference="55"
      description="Current I_A at point 18"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable
      name="I_B_pt[18]"
      valueReference="56"
      description="Current I_B at point 18"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable
      name="t_pt[19]"
      valueReference="57"
      description="Time of point 19"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable
      name="I_A_pt[19]"
      valueReference="58"
      description="Current I_A at point 19"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable
      name="I_B_pt[19]"
      valueReference="59"
      description="Current I_B at point 19"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable
      name="t_pt[20]"
      valueReference="60"
      description="Time of point 20"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable
      name="I_A_pt[20]"
      valueReference="61"
      description="Current I_A at point 20"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable
      name="I_B_pt[20]"
      valueReference="62"
      description="Current I_B at point 20"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable
      name="t_pt[21]"
      valueReference="63"
      description="Time of point 21"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable
      name="I_A_pt[21]"
      valueReference="64"
      description="Current I_A at point 21"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable
      name="I_B_pt[21]"
      valueReference="65"
      description="Current I_B at point 21"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable
      name="t_pt[22]"
      valueReference="66"
      description="Time of point 22"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable
      name="I_A_pt[22]"
      valueReference="67"
      description="Current I_A at point 22"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable
      name="I_B_pt[22]"
      valueReference="68"
      description="Current I_B at point 22"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable
      name="t_pt[23]"
      valueReference="69"
      description="Time of point 23"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable
      name="I_A_pt[23]"
      valueReference="70"
      description="Current I_A at point 23"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable
      name="I_B_pt[23]"
      valueReference="71"
      description="Current I_B at point 23"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable
      name="t_pt[24]"
      valueReference="72"
      description="Time of point 24"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable
      name="I_A_pt[24]"
      valueReference="73"
      description="Current I_A at point 24"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable
      name="I_B_pt[24]"
      valueReference="74"
      description="Current I_B at point 24"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable
      name="t_pt[25]"
      valueReference="75"
      description="Time of point 25"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable
      name="I_A_pt[25]"
      valueReference="76"
      description="Current I_A at point 25"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable
      name="I_B_pt[25]"
      valueReference="77"
      description="Current I_B at point 25"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable
      name="t_pt[26]"
      valueReference="78"
      description="Time of point 26"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable
      name="I_A_pt[26]"
      valueReference="79"
      description="Current I_A at point 26"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable
      name="I_B_pt[26]"
      valueReference="80"
      description="Current I_B at point 26"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable
      name="t_pt[27]"
      valueReference="81"
      description="Time of point 27"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable
      name="I_A_pt[27]"
      valueReference="82"
      description="Current I_A at point 27"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable
      name="I_B_pt[27]"
      valueReference="83"
      description="Current I_B at point 27"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable
      name="t_pt[28]"
      valueReference="84"
      description="Time of point 28"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable
      name="I_A_pt[28]"
      valueReference="85"
      description="Current I_A at point 28"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable
      name="I_B_pt[28]"
      valueReference="86"
      description="Current I_B at point 28"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable
      name="t_pt[29]"
      valueReference="87"
      description="Time of point 29"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable
      name="I_A_pt[29]"
      valueReference="88"
      description="Current I_A at point 29"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable
      name="I_B_pt[29]"
      valueReference="89"
      description="Current I_B at point 29"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable
      name="t_pt[30]"
      valueReference="90"
      description="Time of point 30"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable
      name="I_A_pt[30]"
      valueReference="91"
      description="Current I_A at point 30"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable
      name="I_B_pt[30]"
      valueReference="92"
      description="Current I_B at point 30"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable
      name="t_pt[31]"
      valueReference="93"
      description="Time of point 31"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable
      name="I_A_pt[31]"
      valueReference="94"
      description="Current I_A at point 31"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable
      name="I_B_pt[31]"
      valueReference="95"
      description="Current I_B at point 31"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable
      name="t_pt[32]"
      valueReference="96"
      description="Time of point 32"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable
      name="I_A_pt[32]"
      valueReference="97"
      description="Current I_A at point 32"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable
      name="I_B_pt[32]"
      valueReference="98"
      description="Current I_B at point 32"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="A" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable
      name="invalid_inputs"
      valueReference="99"
      description="What the FMU does with an input value it cannot use (not finite, outside its range, physically meaningless): refuse the call (an error) or hold the previous value (reported in the log; the 11th hold of the same input in a row is an error)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Enumeration declaredType="InvalidInputs" start="1"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable
      name="max_steps"
      valueReference="100"
      description="Most internal steps (accepted, rejected or discarded trials of the embedded solver, and time events) one DoStep may take; a step that needs more stops with fmi2Discard at the last accepted point (fmi2LastSuccessfulTime), naming what made it slow"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Integer start="100000"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable
      name="inputs_held"
      valueReference="101"
      description="Input values held so far under invalid_inputs = hold (a value that could not be used, replaced by the input&apos;s previous one): a master can watch it for stale inputs"
      causality="output"
      variability="discrete"
      initial="calculated">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
      <Unknown index="102" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies="3 4 5 7 8 10 11 13 14 16 17 19 20 22 23 25 26 28 29 31 32 34 35 37 38 40 41 43 44 46 47 49 50 52 53 55 56 58 59 61 62 64 65 67 68 70 71 73 74 76 77 79 80 82 83 85 86 88 89 91 92 94 95 97 98" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="2" dependencies="3 4 6 7 9 10 12 13 15 16 18 19 21 22 24 25 27 28 30 31 33 34 36 37 39 40 42 43 45 46 48 49 51 52 54 55 57 58 60 61 63 64 66 67 69 70 72 73 75 76 78 79 81 82 84 85 87 88 90 91 93 94 96 97 99" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="102" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
