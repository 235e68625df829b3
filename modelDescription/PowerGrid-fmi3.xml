<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="PowerGrid" instantiationToken="{126e0328-e62f-8f21-a2ca-20424dc244b3}" description="Aggregated grid: one inertia, load damping, load steps; outputs the grid frequency." author="HydroGenerator developers" version="0.1.0" generationTool="hydrogenerator 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="PowerGrid" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false" canHandleVariableCommunicationStepSize="true"/>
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
    <Category name="logStatusWarning" description="Log messages when returning fmi3Warning status."/>
    <Category name="logStatusDiscard" description="Log messages when returning fmi3Discard status."/>
    <Category name="logStatusError" description="Log messages when returning fmi3Error status."/>
    <Category name="logStatusFatal" description="Log messages when returning fmi3Fatal status."/>
    <Category name="logStatusPending" description="Log messages when returning fmi3Pending status."/>
    <Category name="logAll" description="Log all messages."/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="60.0" tolerance="1e-6" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time"/>
    <Float64 name="P_gen" valueReference="1" description="Electrical power delivered by the generator." causality="input" variability="continuous" unit="W" min="-1000000000000.0" max="1000000000000.0" start="70000000.0"/>
    <Float64 name="f" valueReference="2" description="Grid frequency." causality="output" variability="continuous" unit="Hz"/>
    <Float64 name="P_load" valueReference="3" description="Load (before frequency dependence)." causality="output" variability="continuous" unit="W"/>
    <Float64 name="angle" valueReference="4" description="Grid voltage angle [rad, electrical] in the frame turning at grid.f_nominal: the integral of 2*pi*(f - f_nominal), 0 at the start." causality="output" variability="continuous" unit="rad"/>
    <Float64 name="grid.f_nominal" valueReference="5" description="Nominal frequency f0." causality="parameter" variability="fixed" unit="Hz" min="1.0" max="1000.0" start="50.0"/>
    <Float64 name="grid.base_power" valueReference="6" description="Power base S of H and D." causality="parameter" variability="fixed" unit="W" min="1000.0" max="1000000000000.0" start="100000000.0"/>
    <Float64 name="grid.H" valueReference="7" description="Inertia constant of the aggregated rest of the system on base S." causality="parameter" variability="fixed" unit="s" min="0.0" max="100.0" start="4.0"/>
    <Float64 name="grid.D" valueReference="8" description="Load damping D [pu power / pu frequency]." causality="parameter" variability="fixed" unit="1" min="0.0" max="10.0" start="1.0"/>
    <Float64 name="grid.load" valueReference="9" description="Initial load P_load,0." causality="parameter" variability="fixed" unit="W" min="0.0" max="1000000000000.0" start="70000000.0"/>
    <Float64 name="grid.other_generation" valueReference="10" description="Constant generation of non-regulating units." causality="parameter" variability="fixed" unit="W" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="grid.step_time" valueReference="11" description="Time of the load step." causality="parameter" variability="fixed" unit="s" min="0.0" max="1000000.0" start="10.0"/>
    <Float64 name="grid.step_size" valueReference="12" description="Load step ΔP (positive: more load)." causality="parameter" variability="fixed" unit="W" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="solver.max_step" valueReference="13" description="Largest internal RK4 step; communication steps are split into equal sub-steps no longer than this." causality="parameter" variability="fixed" unit="s" min="1e-6" max="1.0" start="0.001"/>
    <Boolean name="solver.extrapolate_inputs" valueReference="14" description="Follow the real inputs over a communication step with the secant of their last two communication points (a ramp instead of a zero-order hold; steps are held, solver::extrapolation); input derivatives set by the master (fmi2SetRealInputDerivatives) take precedence. false: hold every input over the step." causality="parameter" variability="fixed" start="true"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="2"/>
    <Output valueReference="3"/>
    <Output valueReference="4"/>
    <InitialUnknown valueReference="2"/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="4"/>
  </ModelStructure>
</fmiModelDescription>
