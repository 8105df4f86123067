<?xml version="1.0" encoding="UTF-8"?>
<!-- FMI 3.0, generated from the variable table of Terrain; do not edit. To regenerate, run the
     test tests/model_description.rs with UPDATE_MODEL_DESCRIPTION=1 set. -->
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Terrain"
  instantiationToken="{17add14d-16ab-5bda-25eb-27426faaa205}"
  description="Soil patches of the origami-wheel robot&apos;s floor: the paper&apos;s soil force on a wheel while its contact point is on a patch (Fonseca &amp; Savi 2020, Figs. 14-18)"
  author="The origami_robot developers"
  version="0.1.0"
  copyright="Copyright 2026 the origami_robot developers"
  license="MIT"
  generationTool="origami_robot 0.1.0"
  generationDateAndTime="2026-12-21T00:00:00Z"
  variableNamingConvention="structured">
  <ModelExchange
    modelIdentifier="Terrain"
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
    modelIdentifier="Terrain"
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
  <DefaultExperiment startTime="0.0" stopTime="18.0" tolerance="1e-6" stepSize="0.0002"/>
  <ModelVariables>
    <Float64
      name="time"
      valueReference="82"
      description="Simulation time (the independent variable)"
      causality="independent"
      variability="continuous"/>
    <Float64
      name="x_contact_A"
      valueReference="0"
      description="x position of the floor contact of wheel A (robot output)"
      causality="input"
      variability="continuous"
      unit="m"
      start="0.0"/>
    <Float64
      name="y_contact_A"
      valueReference="1"
      description="y position of the floor contact of wheel A (robot output)"
      causality="input"
      variability="continuous"
      unit="m"
      start="0.0"/>
    <Float64
      name="x_contact_B"
      valueReference="2"
      description="x position of the floor contact of wheel B (robot output)"
      causality="input"
      variability="continuous"
      unit="m"
      start="0.0"/>
    <Float64
      name="y_contact_B"
      valueReference="3"
      description="y position of the floor contact of wheel B (robot output)"
      causality="input"
      variability="continuous"
      unit="m"
      start="0.0"/>
    <Float64
      name="F_A"
      valueReference="4"
      description="Soil force on the radius coordinate of wheel A (0 off the patches)"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="N"/>
    <Float64
      name="F_B"
      valueReference="5"
      description="Soil force on the radius coordinate of wheel B (0 off the patches)"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="N"/>
    <Float64
      name="on_patch_A"
      valueReference="6"
      description="1 while the contact point of wheel A is on a patch, else 0"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="1"/>
    <Float64
      name="on_patch_B"
      valueReference="7"
      description="1 while the contact point of wheel B is on a patch, else 0"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="1"/>
    <Int32
      name="n_patches"
      valueReference="8"
      description="Number of patches in use (1 .. 16)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      start="2"/>
    <Float64
      name="delta1"
      valueReference="9"
      description="Amplitude of the first harmonic of the soil force"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="N"
      start="10.0"/>
    <Float64
      name="omega1"
      valueReference="10"
      description="Angular frequency of the first harmonic"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="rad/s"
      displayUnit="deg/s"
      start="200.0"/>
    <Float64
      name="delta2_A"
      valueReference="11"
      description="Amplitude of the second harmonic on wheel A"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="N"
      start="0.0"/>
    <Float64
      name="delta2_B"
      valueReference="12"
      description="Amplitude of the second harmonic on wheel B"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="N"
      start="0.0"/>
    <Float64
      name="omega2"
      valueReference="13"
      description="Angular frequency of the second harmonic"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="rad/s"
      displayUnit="deg/s"
      start="300.0"/>
    <Float64
      name="rho"
      valueReference="14"
      description="Phase of both harmonics"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="rad"
      displayUnit="deg"
      start="0.0"/>
    <Float64
      name="x_min"
      valueReference="15"
      description="Lower x bound of each patch [m]; the first n_patches are used"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      start="2.0 -6.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="16"/>
    </Float64>
    <Float64
      name="x_max"
      valueReference="16"
      description="Upper x bound of each patch [m]; the first n_patches are used"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      start="7.0 1.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="16"/>
    </Float64>
    <Float64
      name="y_min"
      valueReference="17"
      description="Lower y bound of each patch [m]; the first n_patches are used"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      start="4.0 3.5 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="16"/>
    </Float64>
    <Float64
      name="y_max"
      valueReference="18"
      description="Upper y bound of each patch [m]; the first n_patches are used"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="m"
      start="6.5 14.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="16"/>
    </Float64>
    <Enumeration
      name="invalid_inputs"
      valueReference="79"
      description="What the FMU does with an input value it cannot use (not finite, outside its range, physically meaningless): refuse the call (an error) or hold the previous value (reported in the log; the 11th hold of the same input in a row is an error)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      declaredType="InvalidInputs"
      start="1"/>
    <Int32
      name="max_steps"
      valueReference="80"
      description="Most internal steps (accepted, rejected or discarded trials of the embedded solver, and time events) one DoStep may take; a step that needs more stops with fmi2Discard at the last accepted point (fmi2LastSuccessfulTime), naming what made it slow"
      causality="parameter"
      variability="fixed"
      initial="exact"
      start="100000"/>
    <Int32
      name="inputs_held"
      valueReference="81"
      description="Input values held so far under invalid_inputs = hold (a value that could not be used, replaced by the input&apos;s previous one): a master can watch it for stale inputs"
      causality="output"
      variability="discrete"
      initial="calculated"/>
    <Float64
      name="eventIndicator.patch_A"
      valueReference="83"
      description="Event indicator: Signed distance [m] of wheel A&apos;s contact point to the boundary of the patches: positive on a patch"
      causality="local"
      variability="continuous"
      initial="calculated"/>
    <Float64
      name="eventIndicator.patch_B"
      valueReference="84"
      description="Event indicator: Signed distance [m] of wheel B&apos;s contact point to the boundary of the patches: positive on a patch"
      causality="local"
      variability="continuous"
      initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="4" dependencies="0 1" dependenciesKind="dependent dependent"/>
    <Output valueReference="5" dependencies="2 3" dependenciesKind="dependent dependent"/>
    <Output valueReference="6" dependencies="0 1" dependenciesKind="dependent dependent"/>
    <Output valueReference="7" dependencies="2 3" dependenciesKind="dependent dependent"/>
    <Output valueReference="81" dependencies=""/>
    <InitialUnknown valueReference="4" dependencies="0 1 8 9 10 11 13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="5" dependencies="2 3 8 9 10 12 13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="6" dependencies="0 1 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="7" dependencies="2 3 8 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="81" dependencies=""/>
    <EventIndicator valueReference="83"/>
    <EventIndicator valueReference="84"/>
  </ModelStructure>
</fmiModelDescription>
