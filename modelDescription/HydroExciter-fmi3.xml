<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HydroExciter" instantiationToken="{fab5c430-33c9-17d2-2be1-ae32b94024e2}" description="Static exciter with voltage regulator (IEEE 421.5 ST1A-type, transient gain reduction): drives the generator&apos;s relative field input from its terminal voltage." author="HydroGenerator developers" version="0.1.0" generationTool="hydrogenerator 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="HydroExciter" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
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
    <Float64 name="V_t" valueReference="1" description="Generator terminal voltage [pu] (HydroGenerator output V_t)." causality="input" variability="continuous" unit="1" min="0.0" max="3.0" start="1.0"/>
    <Float64 name="V_ref" valueReference="2" description="Voltage set point [pu]; its start value is the generator&apos;s init.V_t (the regulator starts in equilibrium at any start value, a later change moves the set point)." causality="input" variability="continuous" unit="1" min="0.0" max="3.0" start="1.0"/>
    <Float64 name="excitation" valueReference="3" description="Relative field E_fd/exciter.E_fd0 for HydroGenerator&apos;s input excitation (1 at the start)." causality="output" variability="continuous" unit="1"/>
    <Float64 name="E_fd" valueReference="4" description="Field voltage [pu, air-gap-line base]." causality="output" variability="continuous" unit="1"/>
    <Float64 name="exciter.K_A" valueReference="5" description="Regulator gain K_A [pu field voltage per pu voltage error] (steady-state gain)." causality="parameter" variability="fixed" unit="1" min="1.0" max="10000.0" start="200.0"/>
    <Float64 name="exciter.T_R" valueReference="6" description="Time constant of the terminal-voltage transducer." causality="parameter" variability="fixed" unit="s" min="0.001" max="1.0" start="0.02"/>
    <Float64 name="exciter.T_C" valueReference="7" description="Lead time constant of the transient gain reduction (transient gain K_A*T_C/T_B)." causality="parameter" variability="fixed" unit="s" min="0.0" max="100.0" start="1.0"/>
    <Float64 name="exciter.T_B" valueReference="8" description="Lag time constant of the transient gain reduction." causality="parameter" variability="fixed" unit="s" min="0.001" max="100.0" start="10.0"/>
    <Float64 name="exciter.T_A" valueReference="9" description="Time constant of the regulator and rectifier bridge." causality="parameter" variability="fixed" unit="s" min="0.001" max="10.0" start="0.02"/>
    <Float64 name="exciter.E_max" valueReference="10" description="Largest field voltage [pu, air-gap-line base of the generator]." causality="parameter" variability="fixed" unit="1" min="0.0" max="50.0" start="4.5"/>
    <Float64 name="exciter.E_min" valueReference="11" description="Smallest field voltage [pu] (not below 0: the generator&apos;s excitation is non-negative)." causality="parameter" variability="fixed" unit="1" min="0.0" max="50.0" start="0.0"/>
    <Float64 name="exciter.E_fd0" valueReference="12" description="The generator&apos;s start field E_fd,0 [pu] (HydroGenerator&apos;s calculated parameter init.E_fd): the output excitation is E_fd/E_fd0. Default: the default generator at the default plant&apos;s 70 MW start." causality="parameter" variability="fixed" unit="1" min="0.001" max="50.0" start="1.314"/>
    <Float64 name="solver.max_step" valueReference="13" description="Largest internal RK4 step; communication steps are split into equal sub-steps no longer than this." causality="parameter" variability="fixed" unit="s" min="1e-6" max="1.0" start="0.001"/>
    <Boolean name="solver.extrapolate_inputs" valueReference="14" description="Follow the real inputs over a communication step with the secant of their last two communication points (a ramp instead of a zero-order hold; steps are held, solver::extrapolation); input derivatives set by the master (fmi2SetRealInputDerivatives) take precedence. false: hold every input over the step." causality="parameter" variability="fixed" start="true"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3"/>
    <Output valueReference="4"/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="4"/>
  </ModelStructure>
</fmiModelDescription>
