<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HydroTurbine" guid="{cf98ccd7-cd55-bc5f-e5ac-c0f44c106e8d}" description="Hydraulic turbine with penstock (IEEE 1992 nonlinear model; inelastic or lumped elastic water column)." author="HydroGenerator developers" version="0.1.0" generationTool="hydrogenerator 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="HydroTurbine" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="gate" valueReference="0" description="Gate opening [pu]." causality="input" variability="continuous">
      <Real unit="1" min="0.0" max="1.2" start="0.6633333333333333"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="speed" valueReference="1" description="Rotor speed." causality="input" variability="continuous">
      <Real unit="rad/s" min="0.0" max="1000.0" start="12.083"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="T_hyd" valueReference="2" description="Hydraulic torque on the generator rotor." causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="P_mech" valueReference="3" description="Mechanical power." causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="flow" valueReference="4" description="Turbine flow [pu]." causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="head" valueReference="5" description="Head at the turbine [pu]." causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="turbine.rated_power" valueReference="6" description="Rated mechanical power (per-unit base)." causality="parameter" variability="fixed">
      <Real unit="W" min="1000.0" max="10000000000.0" start="100000000.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="turbine.rated_speed" valueReference="7" description="Rated (synchronous) speed; speed deviations are relative to it." causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0.1" max="1000.0" start="12.083"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="turbine.T_w" valueReference="8" description="Water starting time at rated flow." causality="parameter" variability="fixed">
      <Real unit="s" min="0.01" max="20.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="turbine.A_t" valueReference="9" description="Turbine gain A_t = 1/(g_full_load - g_no_load)." causality="parameter" variability="fixed">
      <Real unit="1" min="0.5" max="2.0" start="1.2"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="turbine.q_nl" valueReference="10" description="No-load flow [pu]." causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="0.5" start="0.08"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="turbine.D_t" valueReference="11" description="Turbine damping D_t [pu power / pu speed at full gate]." causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="5.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="turbine.f_p" valueReference="12" description="Penstock head-loss coefficient f_p [pu head / pu flow^2]." causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="0.2" start="0.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="turbine.elastic" valueReference="0" description="Elastic water column (lumped travelling-wave penstock)." causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="turbine.T_e" valueReference="13" description="Wave travel time L/a of the penstock (elastic model)." causality="parameter" variability="fixed">
      <Real unit="s" min="0.01" max="10.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="turbine.sections" valueReference="0" description="Number of lumped penstock sections (elastic model)." causality="parameter" variability="fixed">
      <Integer min="2" max="200" start="20"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="solver.max_step" valueReference="14" description="Largest internal RK4 step; communication steps are split into equal sub-steps no longer than this." causality="parameter" variability="fixed">
      <Real unit="s" min="1e-6" max="1.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="solver.extrapolate_inputs" valueReference="1" description="Follow the real inputs over a communication step with the secant of their last two communication points (a ramp instead of a zero-order hold; steps are held, solver::extrapolation); input derivatives set by the master (fmi2SetRealInputDerivatives) take precedence. false: hold every input over the step." causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
