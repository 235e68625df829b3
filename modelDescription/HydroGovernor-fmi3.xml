<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HydroGovernor" instantiationToken="{d470548b-2d3f-c112-d420-395d16fff253}" description="Hydro speed governor: PID with permanent droop on gate position, gate servo with rate and position limits (HYGOV-like)." author="HydroGenerator developers" version="0.1.0" generationTool="hydrogenerator 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="HydroGovernor" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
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
    <Float64 name="speed" valueReference="1" description="Measured rotor speed." causality="input" variability="continuous" unit="rad/s" min="0.0" max="1000.0" start="12.083"/>
    <Float64 name="gate_ref" valueReference="2" description="Gate set-point g_ref (load reference) [pu]." causality="input" variability="continuous" unit="1" min="0.0" max="1.5" start="0.6633333333333333"/>
    <Float64 name="gate" valueReference="3" description="Gate position [pu]." causality="output" variability="continuous" unit="1"/>
    <Float64 name="governor.rated_speed" valueReference="4" description="Reference (synchronous) speed." causality="parameter" variability="fixed" unit="rad/s" min="0.1" max="1000.0" start="12.083"/>
    <Float64 name="governor.R" valueReference="5" description="Permanent droop on gate position [pu speed / pu gate]." causality="parameter" variability="fixed" unit="1" min="0.0" max="1.0" start="0.05"/>
    <Float64 name="governor.K_p" valueReference="6" description="Proportional gain (HYGOV 1/r)." causality="parameter" variability="fixed" unit="1" min="0.0" max="100.0" start="3.3333333333333335"/>
    <Float64 name="governor.K_i" valueReference="7" description="Integral gain (HYGOV 1/(r T_r))." causality="parameter" variability="fixed" unit="1/s" min="0.0" max="100.0" start="0.6666666666666666"/>
    <Float64 name="governor.K_d" valueReference="8" description="Derivative gain on the filtered speed." causality="parameter" variability="fixed" unit="s" min="0.0" max="100.0" start="0.0"/>
    <Float64 name="governor.T_f" valueReference="9" description="Speed filter time constant." causality="parameter" variability="fixed" unit="s" min="0.001" max="10.0" start="0.05"/>
    <Float64 name="governor.T_g" valueReference="10" description="Gate servo time constant." causality="parameter" variability="fixed" unit="s" min="0.001" max="10.0" start="0.5"/>
    <Float64 name="governor.VELM" valueReference="11" description="Gate velocity limit [pu/s]." causality="parameter" variability="fixed" unit="1/s" min="0.001" max="10.0" start="0.2"/>
    <Float64 name="governor.G_max" valueReference="12" description="Largest gate opening [pu]." causality="parameter" variability="fixed" unit="1" min="0.0" max="1.5" start="1.0"/>
    <Float64 name="governor.G_min" valueReference="13" description="Smallest gate opening [pu]." causality="parameter" variability="fixed" unit="1" min="0.0" max="1.5" start="0.0"/>
    <Float64 name="solver.max_step" valueReference="14" description="Largest internal RK4 step; communication steps are split into equal sub-steps no longer than this." causality="parameter" variability="fixed" unit="s" min="1e-6" max="1.0" start="0.001"/>
    <Boolean name="solver.extrapolate_inputs" valueReference="15" description="Follow the real inputs over a communication step with the secant of their last two communication points (a ramp instead of a zero-order hold; steps are held, solver::extrapolation); input derivatives set by the master (fmi2SetRealInputDerivatives) take precedence. false: hold every input over the step." causality="parameter" variability="fixed" start="true"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3"/>
    <InitialUnknown valueReference="3"/>
  </ModelStructure>
</fmiModelDescription>
