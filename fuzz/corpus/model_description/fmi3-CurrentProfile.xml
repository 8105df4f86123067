<?xml version="1.0" encoding="UTF-8"?>
<!-- FMI 3.0, generated from the variable table of CurrentProfile; do not edit. To regenerate, run the
     test tests/model_description.rs with UPDATE_MODEL_DESCRIPTION=1 set. -->
<fmiModelDescription
  fmiVersion="3.0"
  modelName="CurrentProfile"
  instantiationToken="{46efed16-fed5-0fec-89af-34d40299c84f}"
  description="Heater currents of the origami-wheel robot as a piecewise-linear profile of time (default: the Fig. 11 manoeuvre driven through the SMA heater)"
  author="The origami_robot developers"
  version="0.1.0"
  copyright="Copyright 2026 the origami_robot developers"
  license="MIT"
  generationTool="origami_robot 0.1.0"
  generationDateAndTime="2026-12-24T00:00:00Z"
  variableNamingConvention="structured">
  <ModelExchange
    modelIdentifier="CurrentProfile"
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
    modelIdentifier="CurrentProfile"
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
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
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
  <DefaultExperiment startTime="0.0" stopTime="30.0" tolerance="1e-6" stepSize="0.01"/>
  <ModelVariables>
    <Float64
      name="time"
      valueReference="102"
      description="Simulation time (the independent variable)"
      causality="independent"
      variability="continuous"
      unit="s"/>
    <Float64
      name="I_A"
      valueReference="0"
      description="Heater current of wheel A (left)"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="A"/>
    <Float64
      name="I_B"
      valueReference="1"
      description="Heater current of wheel B (right)"
      causality="output"
      variability="continuous"
      initial="calculated"
      unit="A"/>
    <Int32
      name="n_points"
      valueReference="2"
      description="Number of points of the profile used (at most 32)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      start="18"/>
    <Float64
      name="t_pt"
      valueReference="3"
      description="Times of the points [s], increasing; the first n_points are used"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="s"
      start="0.0 2.0 2.1 3.6 3.7 6.2 6.3 7.8 7.9 9.8 9.9 19.5 19.6 20.8 20.9 23.6 23.7 30.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="32"/>
    </Float64>
    <Float64
      name="I_A_pt"
      valueReference="4"
      description="Current I_A at each point [A]; the first n_points are used"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="A"
      min="-100.0"
      max="100.0"
      start="0.0 0.0 12.0 12.0 5.0 5.0 5.0 5.0 5.0 5.0 0.0 0.0 12.0 12.0 5.0 5.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="32"/>
    </Float64>
    <Float64
      name="I_B_pt"
      valueReference="5"
      description="Current I_B at each point [A]; the first n_points are used"
      causality="parameter"
      variability="fixed"
      initial="exact"
      unit="A"
      min="-100.0"
      max="100.0"
      start="0.0 0.0 0.0 0.0 0.0 0.0 12.0 12.0 5.0 5.0 5.0 5.0 5.0 5.0 5.0 5.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="32"/>
    </Float64>
    <Enumeration
      name="invalid_inputs"
      valueReference="99"
      description="What the FMU does with an input value it cannot use (not finite, outside its range, physically meaningless): refuse the call (an error) or hold the previous value (reported in the log; the 11th hold of the same input in a row is an error)"
      causality="parameter"
      variability="fixed"
      initial="exact"
      declaredType="InvalidInputs"
      start="1"/>
    <Int32
      name="max_steps"
      valueReference="100"
      description="Most internal steps (accepted, rejected or discarded trials of the embedded solver, and time events) one DoStep may take; a step that needs more stops with fmi2Discard at the last accepted point (fmi2LastSuccessfulTime), naming what made it slow"
      causality="parameter"
      variability="fixed"
      initial="exact"
      start="100000"/>
    <Int32
      name="inputs_held"
      valueReference="101"
      description="Input values held so far under invalid_inputs = hold (a value that could not be used, replaced by the input&apos;s previous one): a master can watch it for stale inputs"
      causality="output"
      variability="discrete"
      initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies=""/>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="101" dependencies=""/>
    <InitialUnknown valueReference="0" dependencies="2 3 4" dependenciesKind="dependent dependent dependent"/>
    <InitialUnknown valueReference="1" dependencies="2 3 5" dependenciesKind="dependent dependent dependent"/>
    <InitialUnknown valueReference="101" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
