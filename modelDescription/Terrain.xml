<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table of Terrain; do not edit. To regenerate, run the test
     tests/model_description.rs with UPDATE_MODEL_DESCRIPTION=1 set. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Terrain"
  guid="{1c3c6c5e-23ce-38d1-75ea-b0d1c6c8b844}"
  description="Soil patches of the origami-wheel robot&apos;s floor: the paper&apos;s soil force on a wheel while its contact point is on a patch (Fonseca &amp; Savi 2020, Figs. 14-18)"
  author="The origami_robot developers"
  version="0.1.0"
  copyright="Copyright 2026 the origami_robot developers"
  license="MIT"
  generationTool="origami_robot 0.1.0"
  generationDateAndTime="2026-12-21T00:00:00Z"
  variableNamingConvention="structured"
  numberOfEventIndicators="2">
  <ModelExchange
    modelIdentifier="Terrain"
    completedIntegratorStepNotNeeded="false"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>
  <CoSimulation
    modelIdentifier="Terrain"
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
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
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
  <DefaultExperiment startTime="0.0" stopTime="18.0" tolerance="1e-6" stepSize="0.0002"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable
      name="x_contact_A"
      valueReference="0"
      description="x position of the floor contact of wheel A (robot output)"
      causality="input"
      variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable
      name="y_contact_A"
      valueReference="1"
      description="y position of the floor contact of wheel A (robot output)"
      causality="input"
      variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable
      name="x_contact_B"
      valueReference="2"
      description="x position of the floor contact of wheel B (robot output)"
      causality="input"
      variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable
      name="y_contact_B"
      valueReference="3"
      description="y position of the floor contact of wheel B (robot output)"
      causality="input"
      variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable
      name="F_A"
      valueReference="4"
      description="Soil force on the radius coordinate of wheel A (0 off the patches)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable
      name="F_B"
      valueReference="5"
      description="Soil force on the radius coordinate of wheel B (0 off the patches)"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable
      name="on_patch_A"
      valueReference="6"
      description="1 while the contact point of wheel A is on a patch, else 0"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable
      name="on_patch_B"
      valueReference="7"
      description="1 while the contact point of wheel B is on a patch, else 0"
      causality="output"
      variability="continuous"
      initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable
      name="n_patches"
      valueReference="8"
      description="Number of patches in use (1 .. 16)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable
      name="delta1"
      valueReference="9"
      description="Amplitude of the first harmonic of the soil force"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="N" start="10.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable
      name="omega1"
      valueReference="10"
      description="Angular frequency of the first harmonic"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="200.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable
      name="delta2_A"
      valueReference="11"
      description="Amplitude of the second harmonic on wheel A"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable
      name="delta2_B"
      valueReference="12"
      description="Amplitude of the second harmonic on wheel B"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable
      name="omega2"
      valueReference="13"
      description="Angular frequency of the second harmonic"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="300.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable
      name="rho"
      valueReference="14"
      description="Phase of both harmonics"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable
      name="x_min[1]"
      valueReference="15"
      description="Lower x bound of patch 1 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="2.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable
      name="x_max[1]"
      valueReference="16"
      description="Upper x bound of patch 1 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="7.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable
      name="y_min[1]"
      valueReference="17"
      description="Lower y bound of patch 1 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="4.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable
      name="y_max[1]"
      valueReference="18"
      description="Upper y bound of patch 1 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="6.5"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable
      name="x_min[2]"
      valueReference="19"
      description="Lower x bound of patch 2 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="-6.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable
      name="x_max[2]"
      valueReference="20"
      description="Upper x bound of patch 2 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="1.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable
      name="y_min[2]"
      valueReference="21"
      description="Lower y bound of patch 2 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="3.5"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable
      name="y_max[2]"
      valueReference="22"
      description="Upper y bound of patch 2 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="14.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable
      name="x_min[3]"
      valueReference="23"
      description="Lower x bound of patch 3 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable
      name="x_max[3]"
      valueReference="24"
      description="Upper x bound of patch 3 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable
      name="y_min[3]"
      valueReference="25"
      description="Lower y bound of patch 3 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable
      name="y_max[3]"
      valueReference="26"
      description="Upper y bound of patch 3 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable
      name="x_min[4]"
      valueReference="27"
      description="Lower x bound of patch 4 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable
      name="x_max[4]"
      valueReference="28"
      description="Upper x bound of patch 4 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable
      name="y_min[4]"
      valueReference="29"
      description="Lower y bound of patch 4 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable
      name="y_max[4]"
      valueReference="30"
      description="Upper y bound of patch 4 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable
      name="x_min[5]"
      valueReference="31"
      description="Lower x bound of patch 5 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable
      name="x_max[5]"
      valueReference="32"
      description="Upper x bound of patch 5 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable
      name="y_min[5]"
      valueReference="33"
      description="Lower y bound of patch 5 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable
      name="y_max[5]"
      valueReference="34"
      description="Upper y bound of patch 5 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable
      name="x_min[6]"
      valueReference="35"
      description="Lower x bound of patch 6 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable
      name="x_max[6]"
      valueReference="36"
      description="Upper x bound of patch 6 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable
      name="y_min[6]"
      valueReference="37"
      description="Lower y bound of patch 6 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable
      name="y_max[6]"
      valueReference="38"
      description="Upper y bound of patch 6 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable
      name="x_min[7]"
      valueReference="39"
      description="Lower x bound of patch 7 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable
      name="x_max[7]"
      valueReference="40"
      description="Upper x bound of patch 7 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable
      name="y_min[7]"
      valueReference="41"
      description="Lower y bound of patch 7 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable
      name="y_max[7]"
      valueReference="42"
      description="Upper y bound of patch 7 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable
      name="x_min[8]"
      valueReference="43"
      description="Lower x bound of patch 8 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable
      name="x_max[8]"
      valueReference="44"
      description="Upper x bound of patch 8 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable
      name="y_min[8]"
      valueReference="45"
      description="Lower y bound of patch 8 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable
      name="y_max[8]"
      valueReference="46"
      description="Upper y bound of patch 8 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable
      name="x_min[9]"
      valueReference="47"
      description="Lower x bound of patch 9 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable
      name="x_max[9]"
      valueReference="48"
      description="Upper x bound of patch 9 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable
      name="y_min[9]"
      valueReference="49"
      description="Lower y bound of patch 9 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable
      name="y_max[9]"
      valueReference="50"
      description="Upper y bound of patch 9 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable
      name="x_min[10]"
      valueReference="51"
      description="Lower x bound of patch 10 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable
      name="x_max[10]"
      valueReference="52"
      description="Upper x bound of patch 10 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable
      name="y_min[10]"
      valueReference="53"
      description="Lower y bound of patch 10 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable
      name="y_max[10]"
      valueReference="54"
      description="Upper y bound of patch 10 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable
      name="x_min[11]"
      valueReference="55"
      description="Lower x bound of patch 11 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable
      name="x_max[11]"
      valueReference="56"
      description="Upper x bound of patch 11 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable
      name="y_min[11]"
      valueReference="57"
      description="Lower y bound of patch 11 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable
      name="y_max[11]"
      valueReference="58"
      description="Upper y bound of patch 11 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable
      name="x_min[12]"
      valueReference="59"
      description="Lower x bound of patch 12 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable
      name="x_max[12]"
      valueReference="60"
      description="Upper x bound of patch 12 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable
      name="y_min[12]"
      valueReference="61"
      description="Lower y bound of patch 12 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable
      name="y_max[12]"
      valueReference="62"
      description="Upper y bound of patch 12 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable
      name="x_min[13]"
      valueReference="63"
      description="Lower x bound of patch 13 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable
      name="x_max[13]"
      valueReference="64"
      description="Upper x bound of patch 13 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable
      name="y_min[13]"
      valueReference="65"
      description="Lower y bound of patch 13 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable
      name="y_max[13]"
      valueReference="66"
      description="Upper y bound of patch 13 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable
      name="x_min[14]"
      valueReference="67"
      description="Lower x bound of patch 14 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable
      name="x_max[14]"
      valueReference="68"
      description="Upper x bound of patch 14 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable
      name="y_min[14]"
      valueReference="69"
      description="Lower y bound of patch 14 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable
      name="y_max[14]"
      valueReference="70"
      description="Upper y bound of patch 14 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable
      name="x_min[15]"
      valueReference="71"
      description="Lower x bound of patch 15 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable
      name="x_max[15]"
      valueReference="72"
      description="Upper x bound of patch 15 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable
      name="y_min[15]"
      valueReference="73"
      description="Lower y bound of patch 15 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable
      name="y_max[15]"
      valueReference="74"
      description="Upper y bound of patch 15 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable
      name="x_min[16]"
      valueReference="75"
      description="Lower x bound of patch 16 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable
      name="x_max[16]"
      valueReference="76"
      description="Upper x bound of patch 16 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable
      name="y_min[16]"
      valueReference="77"
      description="Lower y bound of patch 16 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable
      name="y_max[16]"
      valueReference="78"
      description="Upper y bound of patch 16 (floor frame)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable
      name="invalid_inputs"
      valueReference="79"
      description="What the FMU does with an input value it cannot use (not finite, outside its range, physically meaningless): refuse the call (an error) or hold the previous value (reported in the log; the 11th hold of the same input in a row is an error)"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Enumeration declaredType="InvalidInputs" start="1"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable
      name="max_steps"
      valueReference="80"
      description="Most internal steps (accepted, rejected or discarded trials of the embedded solver, and time events) one DoStep may take; a step that needs more stops with fmi2Discard at the last accepted point (fmi2LastSuccessfulTime), naming what made it slow"
      causality="parameter"
      variability="fixed"
      initial="exact">
      <Integer start="100000"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable
      name="inputs_held"
      valueReference="81"
      description="Input values held so far under invalid_inputs = hold (a value that could not be used, replaced by the input&apos;s previous one): a master can watch it for stale inputs"
      causality="output"
      variability="discrete"
      initial="calculated">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="6" dependencies="3 4" dependenciesKind="dependent dependent"/>
      <Unknown index="7" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="8" dependencies="3 4" dependenciesKind="dependent dependent"/>
      <Unknown index="82" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="5" dependencies="1 2 9 10 11 12 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="6" dependencies="3 4 9 10 11 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="7" dependencies="1 2 9 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="8" dependencies="3 4 9 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
