<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HydroGovernor" guid="{de826b2f-b00e-e0cd-f4cd-02b0a35dde04}" description="Hydro speed governor: PID with permanent droop on gate position, gate servo with rate and position limits (HYGOV-like)." author="HydroGenerator developers" version="0.1.0" generationTool="hydrogenerator 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="HydroGovernor" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="speed" valueReference="0" description="Measured rotor speed." causality="input" variability="continuous">
      <Real unit="rad/s" min="0.0" max="1000.0" start="12.083"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="gate_ref" valueReference="1" description="Gate set-point g_ref (load reference) [pu]." causality="input" variability="continuous">
      <Real unit="1" min="0.0" max="1.5" start="0.6633333333333333"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="gate" valueReference="2" description="Gate position [pu]." causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="governor.rated_speed" valueReference="3" description="Reference (synchronous) speed." causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0.1" max="1000.0" start="12.083"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="governor.R" valueReference="4" description="Permanent droop on gate position [pu speed / pu gate]." causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="1.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="governor.K_p" valueReference="5" description="Proportional gain (HYGOV 1/r)." causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="100.0" start="3.3333333333333335"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="governor.K_i" valueReference="6" description="Integral gain (HYGOV 1/(r T_r))." causality="parameter" variability="fixed">
      <Real unit="1/s" min="0.0" max="100.0" start="0.6666666666666666"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="governor.K_d" valueReference="7" description="Derivative gain on the filtered speed." causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="governor.T_f" valueReference="8" description="Speed filter time constant." causality="parameter" variability="fixed">
      <Real unit="s" min="0.001" max="10.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="governor.T_g" valueReference="9" description="Gate servo time constant." causality="parameter" variability="fixed">
      <Real unit="s" min="0.001" max="10.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="governor.VELM" valueReference="10" description="Gate velocity limit [pu/s]." causality="parameter" variability="fixed">
      <Real unit="1/s" min="0.001" max="10.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="governor.G_max" valueReference="11" description="Largest gate opening [pu]." causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="1.5" start="1.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="governor.G_min" valueReference="12" description="Smallest gate opening [pu]." causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="1.5" start="0.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="solver.max_step" valueReference="13" description="Largest internal RK4 step; communication steps are split into equal sub-steps no longer than this." causality="parameter" variability="fixed">
      <Real unit="s" min="1e-6" max="1.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="solver.extrapolate_inputs" valueReference="0" description="Follow the real inputs over a communication step with the secant of their last two communication points (a ramp instead of a zero-order hold; steps are held, solver::extrapolation); input derivatives set by the master (fmi2SetRealInputDerivatives) take precedence. false: hold every input over the step." causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
