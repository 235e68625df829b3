<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PowerGrid" guid="{81196d05-e081-4ded-18b2-8215847e7d54}" description="Aggregated grid: one inertia, load damping, load steps; outputs the grid frequency." author="HydroGenerator developers" version="0.1.0" generationTool="hydrogenerator 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PowerGrid" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
      <DisplayUnit name="MW" factor="1e-6"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Log all events (state changes, parameter resolution)."/>
    <Category name="logSingularLinearSystems" description="Log singular linear systems."/>
    <Category name="logNonlinearSystems" description="Log nonlinear systems (Newton iterations of the implicit solver)."/>
    <Category name="logDynamicStatesSelection" description="Log dynamic state selection."/>
    <Category name="logStatusWarning" description="Log messages when returning fmi2Warning status."/>
    <Category name="logStatusDiscard" description="Log messages when returning fmi2Discard status."/>
    <Category name="logStatusError" description="Log messages when returning fmi2Error status."/>
    <Category name="logStatusFatal" description="Log messages when returning fmi2Fatal status."/>
    <Category name="logStatusPending" description="Log messages when returning fmi2Pending status."/>
    <Category name="logAll" description="Log all messages."/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="60.0" tolerance="1e-6" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="P_gen" valueReference="0" description="Electrical power delivered by the generator." causality="input" variability="continuous">
      <Real unit="W" min="-1000000000000.0" max="1000000000000.0" start="70000000.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="f" valueReference="1" description="Grid frequency." causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="P_load" valueReference="2" description="Load (before frequency dependence)." causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="angle" valueReference="3" description="Grid voltage angle [rad, electrical] in the frame turning at grid.f_nominal: the integral of 2*pi*(f - f_nominal), 0 at the start." causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="grid.f_nominal" valueReference="4" description="Nominal frequency f0." causality="parameter" variability="fixed">
      <Real unit="Hz" min="1.0" max="1000.0" start="50.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="grid.base_power" valueReference="5" description="Power base S of H and D." causality="parameter" variability="fixed">
      <Real unit="W" min="1000.0" max="1000000000000.0" start="100000000.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="grid.H" valueReference="6" description="Inertia constant of the aggregated rest of the system on base S." causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="100.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="grid.D" valueReference="7" description="Load damping D [pu power / pu frequency]." causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="10.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="grid.load" valueReference="8" description="Initial load P_load,0." causality="parameter" variability="fixed">
      <Real unit="W" min="0.0" max="1000000000000.0" start="70000000.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="grid.other_generation" valueReference="9" description="Constant generation of non-regulating units." causality="parameter" variability="fixed">
      <Real unit="W" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="grid.step_time" valueReference="10" description="Time of the load step." causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="1000000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="grid.step_size" valueReference="11" description="Load step ΔP (positive: more load)." causality="parameter" variability="fixed">
      <Real unit="W" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="solver.max_step" valueReference="12" description="Largest internal RK4 step; communication steps are split into equal sub-steps no longer than this." causality="parameter" variability="fixed">
      <Real unit="s" min="1e-6" max="1.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="solver.extrapolate_inputs" valueReference="0" description="Follow the real inputs over a communication step with the secant of their last two communication points (a ramp instead of a zero-order hold; steps are held, solver::extrapolation); input derivatives set by the master (fmi2SetRealInputDerivatives) take precedence. false: hold every input over the step." causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
