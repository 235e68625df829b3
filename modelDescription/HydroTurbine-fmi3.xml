<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HydroTurbine" instantiationToken="{d61d93ad-bebd-c333-3ad5-daa9078bb87a}" description="Hydraulic turbine with penstock (IEEE 1992 nonlinear model; inelastic or lumped elastic water column)." author="HydroGenerator developers" version="0.1.0" generationTool="hydrogenerator 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="HydroTurbine" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
      <DisplayUnit name="MN.m" factor="1e-6"/>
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
    <Float64 name="gate" valueReference="1" description="Gate opening [pu]." causality="input" variability="continuous" unit="1" min="0.0" max="1.2" start="0.6633333333333333"/>
    <Float64 name="speed" valueReference="2" description="Rotor speed." causality="input" variability="continuous" unit="rad/s" min="0.0" max="1000.0" start="12.083"/>
    <Float64 name="T_hyd" valueReference="3" description="Hydraulic torque on the generator rotor." causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="P_mech" valueReference="4" description="Mechanical power." causality="output" variability="continuous" unit="W"/>
    <Float64 name="flow" valueReference="5" description="Turbine flow [pu]." causality="output" variability="continuous" unit="1"/>
    <Float64 name="head" valueReference="6" description="Head at the turbine [pu]." causality="output" variability="continuous" unit="1"/>
    <Float64 name="turbine.rated_power" valueReference="7" description="Rated mechanical power (per-unit base)." causality="parameter" variability="fixed" unit="W" min="1000.0" max="10000000000.0" start="100000000.0"/>
    <Float64 name="turbine.rated_speed" valueReference="8" description="Rated (synchronous) speed; speed deviations are relative to it." causality="parameter" variability="fixed" unit="rad/s" min="0.1" max="1000.0" start="12.083"/>
    <Float64 name="turbine.T_w" valueReference="9" description="Water starting time at rated flow." causality="parameter" variability="fixed" unit="s" min="0.01" max="20.0" start="1.0"/>
    <Float64 name="turbine.A_t" valueReference="10" description="Turbine gain A_t = 1/(g_full_load - g_no_load)." causality="parameter" variability="fixed" unit="1" min="0.5" max="2.0" start="1.2"/>
    <Float64 name="turbine.q_nl" valueReference="11" description="No-load flow [pu]." causality="parameter" variability="fixed" unit="1" min="0.0" max="0.5" start="0.08"/>
    <Float64 name="turbine.D_t" valueReference="12" description="Turbine damping D_t [pu power / pu speed at full gate]." causality="parameter" variability="fixed" unit="1" min="0.0" max="5.0" start="0.5"/>
    <Float64 name="turbine.f_p" valueReference="13" description="Penstock head-loss coefficient f_p [pu head / pu flow^2]." causality="parameter" variability="fixed" unit="1" min="0.0" max="0.2" start="0.0"/>
    <Boolean name="turbine.elastic" valueReference="14" description="Elastic water column (lumped travelling-wave penstock)." causality="parameter" variability="fixed" start="false"/>
    <Float64 name="turbine.T_e" valueReference="15" description="Wave travel time L/a of the penstock (elastic model)." causality="parameter" variability="fixed" unit="s" min="0.01" max="10.0" start="0.5"/>
    <Int64 name="turbine.sections" valueReference="16" description="Number of lumped penstock sections (elastic model)." causality="parameter" variability="fixed" min="2" max="200" start="20"/>
    <Float64 name="solver.max_step" valueReference="17" description="Largest internal RK4 step; communication steps are split into equal sub-steps no longer than this." causality="parameter" variability="fixed" unit="s" min="1e-6" max="1.0" start="0.001"/>
    <Boolean name="solver.extrapolate_inputs" valueReference="18" description="Follow the real inputs over a communication step with the secant of their last two communication points (a ramp instead of a zero-order hold; steps are held, solver::extrapolation); input derivatives set by the master (fmi2SetRealInputDerivatives) take precedence. false: hold every input over the step." causality="parameter" variability="fixed" start="true"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3"/>
    <Output valueReference="4"/>
    <Output valueReference="5"/>
    <Output valueReference="6"/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="6"/>
  </ModelStructure>
</fmiModelDescription>
