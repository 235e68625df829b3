<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HydroGenerator" guid="{bb4e7912-91c6-1ade-fb9e-53c767b8bdcc}" description="Hydropower generator rotor and guide bearings: shaft orbit, bearing loads, magnetic pull and air gap (co-simulation)." author="HydroGenerator developers" version="0.1.0" generationTool="hydrogenerator 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="HydroGenerator" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
      <DisplayUnit name="um" factor="1000000.0"/>
    </Unit>
    <Unit name="m4">
      <BaseUnit m="4"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="t" factor="0.001"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
      <DisplayUnit name="MN.m" factor="1e-6"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="MN/m" factor="1e-6"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
      <DisplayUnit name="kN.s/m" factor="0.001"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="GPa" factor="1e-9"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
    </Unit>
    <Unit name="Pa.s">
      <BaseUnit kg="1" m="-1" s="-1"/>
      <DisplayUnit name="mPa.s" factor="1000.0"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
      <DisplayUnit name="MW" factor="1e-6"/>
    </Unit>
    <Unit name="var">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kvar" factor="0.001"/>
      <DisplayUnit name="Mvar" factor="1e-6"/>
    </Unit>
    <Unit name="VA">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kVA" factor="0.001"/>
      <DisplayUnit name="MVA" factor="1e-6"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
      <DisplayUnit name="kV" factor="0.001"/>
    </Unit>
    <Unit name="T">
      <BaseUnit kg="1" s="-2" A="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="BearingModel">
      <Enumeration>
        <Item name="linear" value="0" description="Linear guide bearings (stiffness and damping coefficients)."/>
        <Item name="tilting_pad" value="1" description="Tilting-pad guide bearings (bearing.upper.*, bearing.lower.*)."/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="MagneticModel">
      <Enumeration>
        <Item name="linear" value="0" description="Linear per-pole law (stiffness magnetic.k_m or k_radial)."/>
        <Item name="maxwell" value="1" description="Normal Maxwell stress of the fundamental air-gap field (nonlinear)."/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ShapeCase">
      <Enumeration>
        <Item name="two_shapes" value="0" description="Each edge its own shape."/>
        <Item name="mean" value="1" description="Mean shape on both edges."/>
        <Item name="upper_only" value="2" description="Upper edge carries upper+lower, lower edge none."/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ElectricalModel">
      <Enumeration>
        <Item name="paper_b" value="0" description="Paper B&apos;s tangential pole force (magnetic.k_tangential, magnetic.c_tangential, magnetic.torque_law)."/>
        <Item name="salient_pole" value="1" description="Two-axis salient-pole model with field and damper circuits (GENSAL / model 2.1) on electrical.x_grid."/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="RimReduction">
      <Enumeration>
        <Item name="none" value="0" description="The full ring of curved-beam elements (3 DOFs per node)."/>
        <Item name="modal" value="1" description="The ring on rim.modes fixed-interface modes plus static corrections; hub, rotor and electrical states physical."/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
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
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="f_grid" valueReference="0" description="Grid (electrical) frequency; mechanical speed 4*pi*f_grid/n." causality="input" variability="continuous">
      <Real unit="Hz" min="0.0" max="1000.0" start="50.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="excitation" valueReference="1" description="Relative field excitation, 1 = the start&apos;s field: salient_pole, field voltage E_fd = excitation * init.E_fd; paper_b, the magnetic forces scale with its square. 0: the unmagnetised machine (no magnetic force in any model)." causality="input" variability="continuous">
      <Real unit="1" min="0.0" max="5.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="T_hyd" valueReference="2" description="Turbine (hydraulic) torque on the rotor, driving it when positive; the machine starts at the operating point where T_el balances it (tilting_pad_rig: not used)." causality="input" variability="continuous">
      <Real unit="N.m" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="V_grid" valueReference="3" description="Grid voltage magnitude [pu of electrical.rated_voltage] behind electrical.x_grid (salient_pole; 0: a bolted fault at the grid bus)." causality="input" variability="continuous">
      <Real unit="1" min="0.0" max="2.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="grid.angle" valueReference="4" description="Grid voltage angle [rad, electrical] in the frame turning at electrical.rated_frequency (the convention of RMS tools), used with grid.use_angle instead of integrating f_grid; within a step the angle follows f_grid." causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="breaker" valueReference="0" description="Generator breaker closed: the stator field turns with the grid and the tangential magnetic forces (T_el) act; open: no electrical torque, the excitation&apos;s radial pull stays." causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="shaft.x" valueReference="5" description="Rotor (hub) centre displacement x in the stator frame." causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="shaft.y" valueReference="6" description="Rotor (hub) centre displacement y in the stator frame." causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="shaft.theta_x" valueReference="7" description="Rotor tilt about x (dy/dz = -theta_x)." causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="shaft.theta_y" valueReference="8" description="Rotor tilt about y (dx/dz = theta_y)." causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="speed" valueReference="9" description="Mechanical rotor speed (a state of the flexible-rim and rigid4dof models; imposed for the tilting_pad_rig)." causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="angle" valueReference="10" description="Hub (rotor) angle from the stator x axis, unwrapped; d(angle)/dt = speed." causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="load_angle" valueReference="11" description="Electrical load angle [rad el.]: the rotor&apos;s q-axis (pole pairs times the mean lead of the pole faces) ahead of the grid voltage phasor, electrical.x_grid included, in (-pi, pi] (positive when generating; 0 for models without a speed state)." causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="bearing.Fx" valueReference="12" description="Total guide-bearing reaction on the rotor, x." causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="bearing.Fy" valueReference="13" description="Total guide-bearing reaction on the rotor, y." causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="ump.Fx" valueReference="14" description="Unbalanced magnetic pull on the rotor, x." causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="ump.Fy" valueReference="15" description="Unbalanced magnetic pull on the rotor, y." causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="airgap.min" valueReference="16" description="Smallest rotor-to-stator air gap (rigid model: at the upper or lower pole edge)." causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="airgap.min_angle" valueReference="17" description="Stator-frame angle where the air gap is smallest." causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="rim.expansion" valueReference="18" description="Mean radial displacement of the rim nodes relative to the hub centre (flexible-rim model; 0 otherwise)." causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="rim.ovality" valueReference="19" description="Amplitude of the n = 2 Fourier component of the rim nodes&apos; radial displacement (flexible-rim model; 0 otherwise)." causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="pole.dr" valueReference="20" description="Radial displacement of the rim node of pole probe_pole, from the hub centre (flexible-rim model; 0 otherwise)." causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="pole.dalpha" valueReference="21" description="Tangential displacement of the rim node of pole probe_pole relative to the stator field: relative to the hub plus rim.radius times the hub&apos;s lead on the field, reduced to one pole pitch (flexible-rim model; 0 otherwise)." causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="T_el" valueReference="22" description="Electrical torque from the tangential magnetic forces on the poles, braking the rotor when positive (0 with the breaker open; 0 for the tilting_pad_rig)." causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="P_el" valueReference="23" description="Active electrical power delivered to the grid (0 with the breaker open): salient_pole, the terminal power of the salient-pole model; paper_b, T_el * speed." causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="Q_el" valueReference="24" description="Reactive power at the terminals, positive when supplied (over-excited) (salient_pole; 0 for paper_b)." causality="output" variability="continuous">
      <Real unit="var"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="V_t" valueReference="25" description="Terminal voltage [pu of electrical.rated_voltage]; with the stator open the speed voltage (salient_pole; 0 for paper_b)." causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="I_t" valueReference="26" description="Stator current [pu of the rated current] (salient_pole; 0 for paper_b)." causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="E_fd" valueReference="27" description="Field voltage E_fd = excitation * init.E_fd [pu, air-gap-line base: 1 pu gives 1 pu open-circuit voltage unsaturated] (salient_pole; 0 for paper_b)." causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="E_q" valueReference="28" description="Unsaturated emf behind x_d, the E_q of the phasor diagram [pu] (salient_pole; 0 for paper_b)." causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="field_current" valueReference="29" description="Field current X_ad*I_fd [pu, air-gap-line base] (salient_pole; 0 for paper_b)." causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="bearing.upper.Fx" valueReference="30" description="Upper guide-bearing (a) reaction on the rotor, x." causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="bearing.upper.Fy" valueReference="31" description="Upper guide-bearing (a) reaction on the rotor, y." causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="bearing.upper.eccentricity" valueReference="32" description="Upper journal displacement relative to its housing over the radial bearing clearance (tilting-pad bearings; 0 for linear bearings, which have no clearance)." causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="bearing.upper.load_angle" valueReference="33" description="Direction of the upper journal displacement from +x (pegs of pad k at first_pivot + 2 pi k / N)." causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="bearing.lower.Fx" valueReference="34" description="Lower guide-bearing (b) reaction on the rotor, x." causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="bearing.lower.Fy" valueReference="35" description="Lower guide-bearing (b) reaction on the rotor, y." causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="bearing.lower.eccentricity" valueReference="36" description="Lower journal displacement relative to its housing over the radial bearing clearance (tilting-pad bearings; 0 for linear bearings)." causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="bearing.lower.load_angle" valueReference="37" description="Direction of the lower journal displacement from +x." causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="init.E_fd" valueReference="38" description="Field voltage E_fd,0 of the start [pu, air-gap-line base] (salient_pole; 0 for paper_b): the steady field for T_hyd, init.V_t and V_grid at the start divided by the start&apos;s excitation, so that E_fd = excitation * init.E_fd." causality="calculatedParameter" variability="fixed">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="machine" valueReference="0" description="Machine: a preset name (prototype, paper_b, prototype_tilting_pad, krangfors_g2, krangfors_g2_shapes, paper_a_rig) or the path of a machine file (TOML; absolute, or relative to the FMU resources). Explicitly set parameters override it." causality="parameter" variability="fixed">
      <String start="prototype"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="solver.max_step" valueReference="39" description="Largest internal time step; each communication step is split into equal sub-steps no longer than this." causality="parameter" variability="fixed">
      <Real unit="s" min="1e-7" max="1.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="solver.rho_inf" valueReference="40" description="Spectral radius at infinity of the generalized-alpha integrator (1: no numerical dissipation)." causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="1.0" start="0.9"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="init.steady_state" valueReference="1" description="Start at the steady periodic (unbalance) response instead of at rest." causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="init.speed" valueReference="41" description="Initial rotor speed when the breaker is open at initialisation (0: standstill). With the breaker closed the machine starts synchronised at its operating point (speed 4*pi*f_grid/n); the tilting_pad_rig turns at its imposed rig.speed." causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="solver.extrapolate_inputs" valueReference="2" description="Follow the real inputs over a communication step with the secant of their last two communication points (a ramp instead of a zero-order hold; steps are held, solver::extrapolation); input derivatives set by the master (fmi2SetRealInputDerivatives) take precedence. false: hold every input over the step." causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="rotor.mass" valueReference="42" description="Rotor mass m_r without the pole ring (rigid 4-DOF model)." causality="parameter" variability="fixed">
      <Real unit="kg" min="1.0" max="100000000.0" start="98165.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="rotor.J_d" valueReference="43" description="Diametral moment of inertia J_d of the rotor about its centre (rigid 4-DOF model)." causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1e-6" max="10000000000.0" start="226380.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="rotor.J_p" valueReference="44" description="Polar moment of inertia J_p of the rotor (rigid 4-DOF model)." causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" max="10000000000.0" start="430000.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="rotor.radius" valueReference="45" description="Rotor (pole face) radius (rigid 4-DOF model)." causality="parameter" variability="fixed">
      <Real unit="m" min="0.01" max="50.0" start="2.7625"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="pole.count" valueReference="0" description="Number of poles n; mechanical speed = 4*pi*f_grid/n." causality="parameter" variability="fixed">
      <Integer min="2" max="416" start="52"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="pole.ring_mass" valueReference="46" description="Total mass m_p of the pole ring (rigid 4-DOF model)." causality="parameter" variability="fixed">
      <Real unit="kg" min="0.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="pole.offset" valueReference="47" description="Axial offset l of the pole-ring centre above the rotor centre (rigid 4-DOF model)." causality="parameter" variability="fixed">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="pole.height" valueReference="48" description="Axial height h of the poles (rigid 4-DOF model)." causality="parameter" variability="fixed">
      <Real unit="m" min="0.001" max="20.0" start="1.18"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="shaft.length" valueReference="49" description="Shaft length L between the guide bearings (rigid 4-DOF model)." causality="parameter" variability="fixed">
      <Real unit="m" min="0.001" max="100.0" start="4.7"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="shaft.E" valueReference="50" description="Young&apos;s modulus E of the shaft (rigid 4-DOF model)." causality="parameter" variability="fixed">
      <Real unit="Pa" min="1000000.0" max="10000000000000.0" start="200000000000.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="shaft.I" valueReference="51" description="Area moment of inertia I of the shaft (rigid 4-DOF model)." causality="parameter" variability="fixed">
      <Real unit="m4" min="1e-12" max="100.0" start="0.0045"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="shaft.alpha" valueReference="52" description="Rotor position: distance from the upper bearing a as a fraction of L (rigid 4-DOF model)." causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="0.99" start="0.32"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="bearing.k_a" valueReference="53" description="Stiffness of the upper guide bearing a (rigid 4-DOF model)." causality="parameter" variability="fixed">
      <Real unit="N/m" min="1000.0" max="10000000000000.0" start="165000000.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="bearing.k_b" valueReference="54" description="Stiffness of the lower guide bearing b (rigid 4-DOF model)." causality="parameter" variability="fixed">
      <Real unit="N/m" min="1000.0" max="10000000000000.0" start="165000000.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="bearing.c_a" valueReference="55" description="Damping of the upper guide bearing a (rigid 4-DOF model)." causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="230000.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="bearing.c_b" valueReference="56" description="Damping of the lower guide bearing b (rigid 4-DOF model)." causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="230000.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="stator.radius" valueReference="57" description="Stator bore radius; nominal air gap = stator.radius - rotor.radius." causality="parameter" variability="fixed">
      <Real unit="m" min="0.01" max="50.0" start="4.636"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="magnetic.k_m" valueReference="58" description="Total magnetic (negative) stiffness k_m at excitation 1: -1 = derived from magnetic.flux_density (Behrend, default); &gt;= 0 overrides the linear law (0 = none)." causality="parameter" variability="fixed">
      <Real unit="N/m" min="-1.0" max="1000000000000.0" start="-1.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="unbalance.mass" valueReference="59" description="Unbalance mass m_u (force m_u*r*omega^2; the mass is counted in the rotor mass)." causality="parameter" variability="fixed">
      <Real unit="kg" min="0.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="unbalance.radius" valueReference="60" description="Radius r of the unbalance mass." causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="unbalance.angle" valueReference="61" description="Angular position of the unbalance on the rotor at rotor angle 0." causality="parameter" variability="fixed">
      <Real unit="rad" min="-7.0" max="7.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="magnetic.k_tangential" valueReference="62" description="Tangential (synchronising) magnetic stiffness k_mt per pole at excitation 1, on the pole-face tangential displacement." causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" max="1000000000000.0" start="8750000.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="magnetic.c_tangential" valueReference="63" description="Tangential magnetic (damper-winding) damping per pole at excitation 1." causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="magnetic.torque_law" valueReference="1" description="Torque-angle characteristic of the tangential magnetic force: 0 linear (k_tangential times the pole&apos;s lead on the stator field, Paper B), 1 sinusoidal (same slope at zero load angle, pull-out torque K_s/p)." causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="bearing.model" valueReference="2" description="Guide bearings: 0 linear (rigid machine: bearing.k_a, c_a, k_b, c_b; flexible rim: bearing.k, bearing.c), 1 tilting-pad (bearing.upper.*, bearing.lower.*; rigid machine on journal DOFs, flexible rim on the hub)." causality="parameter" variability="fixed">
      <Enumeration declaredType="BearingModel" min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="bearing.journal_mass" valueReference="64" description="Shaft mass lumped at each journal when the bearings are tilting-pad (the 4-DOF shaft is massless; keeps the journal equations an ODE)." causality="parameter" variability="fixed">
      <Real unit="kg" min="1e-6" max="100000000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="bearing.upper.diameter" valueReference="65" description="Journal diameter D of the upper tilting-pad bearing." causality="parameter" variability="fixed">
      <Real unit="m" min="0.001" max="20.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="bearing.upper.length" valueReference="66" description="Pad axial length L of the upper tilting-pad bearing." causality="parameter" variability="fixed">
      <Real unit="m" min="0.0001" max="10.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="bearing.upper.pads" valueReference="3" description="Number of pads N of the upper tilting-pad bearing (pegs equally spaced)." causality="parameter" variability="fixed">
      <Integer min="1" max="32" start="8"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="bearing.upper.pad_arc" valueReference="67" description="Pad arc of the upper tilting-pad bearing (Paper A: 25.9 deg)." causality="parameter" variability="fixed">
      <Real unit="rad" min="0.01" max="6.283185307179586" start="0.45204"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="bearing.upper.pivot_offset" valueReference="68" description="Pivot offset (fraction of the arc from the leading edge) of the upper bearing." causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="1.0" start="0.6"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="bearing.upper.preload" valueReference="69" description="Preload m = 1 - c_b/c_p of the upper bearing." causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="0.95" start="0.18"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="bearing.upper.clearance" valueReference="70" description="Radial bearing (pivot-circle) clearance c_b of the upper bearing." causality="parameter" variability="fixed">
      <Real unit="m" min="1e-7" max="0.1" start="0.00013"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="bearing.upper.viscosity" valueReference="71" description="Oil dynamic viscosity (isoviscous film) of the upper bearing." causality="parameter" variability="fixed">
      <Real unit="Pa.s" min="1e-5" max="10.0" start="0.028"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="bearing.upper.first_pivot" valueReference="72" description="Angle of the first peg from +x of the upper bearing." causality="parameter" variability="fixed">
      <Real unit="rad" min="-7.0" max="7.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="bearing.upper.coefficient_source" valueReference="4" description="k^max/k^min(eps) of the upper bearing: 0 pad solver tables, 1 exponential fits of them." causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="bearing.upper.load_angle_model" valueReference="5" description="Load-angle dependence of the upper bearing: 0 periodic (Paper A eqs. 1-8), 1 constant at k^max, 2 constant at k^min." causality="parameter" variability="fixed">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="bearing.upper.cross_stiffness" valueReference="3" description="Keep the cross-coupled stiffness of the upper bearing." causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="bearing.upper.cross_damping" valueReference="4" description="Keep the cross-coupled damping of the upper bearing." causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="bearing.upper.secant_damping" valueReference="5" description="Apply the secant average [PaperA, eq. 10] to the damping of the upper bearing too (default: stiffness only)." causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="bearing.upper.reduction_ratio" valueReference="73" description="Frequency of Lund&apos;s pad reduction over the speed (1 synchronous, 0 static) for the upper bearing." causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="10.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="bearing.upper.cavitation" valueReference="6" description="Cavitation model of the upper bearing&apos;s pad solver: 0 Reynolds condition, 1 Guembel (half-Sommerfeld)." causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="bearing.upper.mesh_theta" valueReference="7" description="Pad solver intervals along the arc, upper bearing." causality="parameter" variability="fixed">
      <Integer min="4" max="400" start="40"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="bearing.upper.mesh_z" valueReference="8" description="Pad solver intervals over the half length, upper bearing." causality="parameter" variability="fixed">
      <Integer min="1" max="200" start="12"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="bearing.upper.map_eps_max" valueReference="74" description="Largest eccentricity ratio of the coefficient map, upper bearing." causality="parameter" variability="fixed">
      <Real unit="1" min="0.1" max="0.99" start="0.95"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="bearing.upper.map_n_eps" valueReference="9" description="Eccentricities in the coefficient map, upper bearing." causality="parameter" variability="fixed">
      <Integer min="4" max="200" start="20"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="bearing.upper.map_n_alpha" valueReference="10" description="Load angles per pad pitch in the coefficient map, upper bearing." causality="parameter" variability="fixed">
      <Integer min="3" max="200" start="16"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="bearing.lower.diameter" valueReference="75" description="Journal diameter D of the lower tilting-pad bearing." causality="parameter" variability="fixed">
      <Real unit="m" min="0.001" max="20.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="bearing.lower.length" valueReference="76" description="Pad axial length L of the lower tilting-pad bearing." causality="parameter" variability="fixed">
      <Real unit="m" min="0.0001" max="10.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="bearing.lower.pads" valueReference="11" description="Number of pads N of the lower tilting-pad bearing (pegs equally spaced)." causality="parameter" variability="fixed">
      <Integer min="1" max="32" start="8"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="bearing.lower.pad_arc" valueReference="77" description="Pad arc of the lower tilting-pad bearing (Paper A: 25.9 deg)." causality="parameter" variability="fixed">
      <Real unit="rad" min="0.01" max="6.283185307179586" start="0.45204"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="bearing.lower.pivot_offset" valueReference="78" description="Pivot offset (fraction of the arc from the leading edge) of the lower bearing." causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="1.0" start="0.6"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="bearing.lower.preload" valueReference="79" description="Preload m = 1 - c_b/c_p of the lower bearing." causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="0.95" start="0.18"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="bearing.lower.clearance" valueReference="80" description="Radial bearing (pivot-circle) clearance c_b of the lower bearing." causality="parameter" variability="fixed">
      <Real unit="m" min="1e-7" max="0.1" start="0.00013"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="bearing.lower.viscosity" valueReference="81" description="Oil dynamic viscosity (isoviscous film) of the lower bearing." causality="parameter" variability="fixed">
      <Real unit="Pa.s" min="1e-5" max="10.0" start="0.028"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="bearing.lower.first_pivot" valueReference="82" description="Angle of the first peg from +x of the lower bearing." causality="parameter" variability="fixed">
      <Real unit="rad" min="-7.0" max="7.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="bearing.lower.coefficient_source" valueReference="12" description="k^max/k^min(eps) of the lower bearing: 0 pad solver tables, 1 exponential fits of them." causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="bearing.lower.load_angle_model" valueReference="13" description="Load-angle dependence of the lower bearing: 0 periodic (Paper A eqs. 1-8), 1 constant at k^max, 2 constant at k^min." causality="parameter" variability="fixed">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="bearing.lower.cross_stiffness" valueReference="6" description="Keep the cross-coupled stiffness of the lower bearing." causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="bearing.lower.cross_damping" valueReference="7" description="Keep the cross-coupled damping of the lower bearing." causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="bearing.lower.secant_damping" valueReference="8" description="Apply the secant average [PaperA, eq. 10] to the damping of the lower bearing too (default: stiffness only)." causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="bearing.lower.reduction_ratio" valueReference="83" description="Frequency of Lund&apos;s pad reduction over the speed (1 synchronous, 0 static) for the lower bearing." causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="10.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="bearing.lower.cavitation" valueReference="14" description="Cavitation model of the lower bearing&apos;s pad solver: 0 Reynolds condition, 1 Guembel (half-Sommerfeld)." causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="bearing.lower.mesh_theta" valueReference="15" description="Pad solver intervals along the arc, lower bearing." causality="parameter" variability="fixed">
      <Integer min="4" max="400" start="40"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="bearing.lower.mesh_z" valueReference="16" description="Pad solver intervals over the half length, lower bearing." causality="parameter" variability="fixed">
      <Integer min="1" max="200" start="12"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="bearing.lower.map_eps_max" valueReference="84" description="Largest eccentricity ratio of the coefficient map, lower bearing." causality="parameter" variability="fixed">
      <Real unit="1" min="0.1" max="0.99" start="0.95"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="bearing.lower.map_n_eps" valueReference="17" description="Eccentricities in the coefficient map, lower bearing." causality="parameter" variability="fixed">
      <Integer min="4" max="200" start="20"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="bearing.lower.map_n_alpha" valueReference="18" description="Load angles per pad pitch in the coefficient map, lower bearing." causality="parameter" variability="fixed">
      <Integer min="3" max="200" start="16"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="magnetic.model" valueReference="19" description="Magnetic pull model: 0 = linear per-pole law, 1 = maxwell (normal Maxwell stress of the fundamental air-gap field, nonlinear; rigid machine: B0 = magnetic.flux_density, flexible rim: B0 derived from magnetic.k_radial, preload checked)." causality="parameter" variability="fixed">
      <Enumeration declaredType="MagneticModel" min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="magnetic.flux_density" valueReference="85" description="Amplitude B0 [T] of the fundamental air-gap flux density at the nominal gap and excitation 1; the source of truth of the magnetic stiffness." causality="parameter" variability="fixed">
      <Real unit="T" min="0.0" max="5.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="magnetic.saturation" valueReference="86" description="Maxwell model: limit [T] of the local flux-density amplitude (0 = no saturation)." causality="parameter" variability="fixed">
      <Real unit="T" min="0.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="magnetic.points_per_pole" valueReference="20" description="Maxwell model: integration points per pole around the circumference (midpoint rule; 8 give the shape loads to ~1e-6, docs/magnetics.md)." causality="parameter" variability="fixed">
      <Integer min="1" max="4000" start="8"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="magnetic.axial_points" valueReference="21" description="Maxwell model: Gauss-Legendre points over the pole height." causality="parameter" variability="fixed">
      <Integer min="1" max="16" start="4"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="shape.scale" valueReference="87" description="Factor on the machine file&apos;s rotor and stator shape deviations (0 = perfectly round)." causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="10000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="shape.case" valueReference="22" description="How the upper/lower shapes act: 0 = two shapes (each edge its own), 1 = mean shape on both edges, 2 = upper edge carries upper+lower, lower edge none." causality="parameter" variability="fixed">
      <Enumeration declaredType="ShapeCase" min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="shape.lever_ratio" valueReference="88" description="Linear model: lever l_s/h of the upper and lower shape forces about the pole-ring centre (thesis: 1/3)." causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="0.5" start="0.3333333333333333"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="electrical.model" valueReference="23" description="Electrical machine model: 0 = paper_b (tangential pole force k_tangential/c_tangential and magnetic.torque_law, as Paper B), 1 = salient_pole (two-axis salient-pole model with field and damper circuits, GENSAL / model 2.1; the paper_b parameters are then ignored)." causality="parameter" variability="fixed">
      <Enumeration declaredType="ElectricalModel" min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="electrical.rated_power" valueReference="89" description="Rated apparent power S: the per-unit power base (torque base S/rated mechanical speed)." causality="parameter" variability="fixed">
      <Real unit="VA" min="1000.0" max="10000000000.0" start="111100000.0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="electrical.power_factor" valueReference="90" description="Rated power factor: rated active power = rated_power * power_factor." causality="parameter" variability="fixed">
      <Real unit="1" min="0.5" max="1.0" start="0.9"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="electrical.rated_voltage" valueReference="91" description="Rated stator voltage, line to line, rms: the per-unit voltage base." causality="parameter" variability="fixed">
      <Real unit="V" min="100.0" max="1000000.0" start="13800.0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="electrical.rated_frequency" valueReference="92" description="Rated frequency: rated mechanical speed = 4*pi*f/pole.count, the base of the per-unit speed and torque." causality="parameter" variability="fixed">
      <Real unit="Hz" min="1.0" max="1000.0" start="50.0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="electrical.x_d" valueReference="93" description="Direct-axis synchronous reactance x_d [pu]." causality="parameter" variability="fixed">
      <Real unit="1" min="0.05" max="5.0" start="1.1"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="electrical.x_q" valueReference="94" description="Quadrature-axis synchronous reactance x_q [pu]." causality="parameter" variability="fixed">
      <Real unit="1" min="0.05" max="5.0" start="0.7"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="electrical.x_d_p" valueReference="95" description="Direct-axis transient reactance x&apos;_d [pu]." causality="parameter" variability="fixed">
      <Real unit="1" min="0.02" max="5.0" start="0.25"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="electrical.x_d_pp" valueReference="96" description="Direct-axis subtransient reactance x&apos;&apos;_d [pu]." causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="5.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="electrical.x_q_pp" valueReference="97" description="Quadrature-axis subtransient reactance x&apos;&apos;_q [pu] (GENSAL has x&apos;&apos;_q = x&apos;&apos;_d; other values give subtransient saliency)." causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="5.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="electrical.x_l" valueReference="98" description="Stator leakage reactance x_l [pu] (below x&apos;&apos;_d and x&apos;&apos;_q)." causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="1.0" start="0.15"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="electrical.T_d0_p" valueReference="99" description="Direct-axis transient open-circuit time constant T&apos;_d0 (field circuit)." causality="parameter" variability="fixed">
      <Real unit="s" min="0.05" max="50.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="electrical.T_d0_pp" valueReference="100" description="Direct-axis subtransient open-circuit time constant T&apos;&apos;_d0 (d-axis damper)." causality="parameter" variability="fixed">
      <Real unit="s" min="0.001" max="2.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="electrical.T_q0_pp" valueReference="101" description="Quadrature-axis subtransient open-circuit time constant T&apos;&apos;_q0 (q-axis damper)." causality="parameter" variability="fixed">
      <Real unit="s" min="0.001" max="2.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="electrical.r_a" valueReference="102" description="Stator (armature) resistance r_a [pu]." causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="0.2" start="0.002"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="electrical.S_1_0" valueReference="103" description="Saturation factor S(1.0) of the quadratic GENSAL saturation function at E&apos;_q = 1.0 pu (0 with S_1_2 = 0: no saturation)." causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="1.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="electrical.S_1_2" valueReference="104" description="Saturation factor S(1.2) at E&apos;_q = 1.2 pu (larger than S_1_0)." causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="5.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="electrical.x_grid" valueReference="105" description="Reactance [pu on the machine base] between the terminals and the grid voltage V_grid: the step-up transformer (typically 0.10-0.15), plus any line." causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="2.0" start="0.15"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="init.V_t" valueReference="106" description="Terminal voltage [pu] of the steady start; with T_hyd and V_grid it fixes the start&apos;s reactive power and the field voltage init.E_fd (not used when electrical.x_grid = 0: the terminals are then the grid bus)." causality="parameter" variability="fixed">
      <Real unit="1" min="0.5" max="1.5" start="1.0"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="grid.use_angle" valueReference="9" description="Take the grid voltage angle from the input grid.angle [rad, electrical] instead of integrating f_grid." causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="rotor.runaway_speed" valueReference="107" description="Runaway speed of the unit (load lost, gates open), for the separation margins of the critical speeds (campbell); 0: assumed 2 times the running speed 4*pi*f_grid/n (Francis units; Kaplan and bulb units reach 2.5-3 times). Not used by the time-domain model." causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="rig.rotor_mass" valueReference="108" description="Rotor mass m of the Paper A rig (shaft and disc)." causality="parameter" variability="fixed">
      <Real unit="kg" min="0.001" max="1000000.0" start="12.0"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="rig.J_d" valueReference="109" description="Diametral moment of inertia of the rig rotor about its centre of mass." causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1e-9" max="1000000.0" start="0.1685"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="rig.J_p" valueReference="110" description="Polar moment of inertia of the rig rotor." causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" max="1000000.0" start="0.01772"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="rig.bearing_span" valueReference="111" description="Distance between the upper and lower guide bearings (disc midway)." causality="parameter" variability="fixed">
      <Real unit="m" min="0.001" max="100.0" start="0.45"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="rig.bracket_stiffness" valueReference="112" description="Bracket stiffness of each bearing housing, x and y (Paper A: 500 MN/m)." causality="parameter" variability="fixed">
      <Real unit="N/m" min="1000.0" max="10000000000000.0" start="500000000.0"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="rig.housing_mass" valueReference="113" description="Mass of each bearing housing on its bracket (Paper A: massless; assumption)." causality="parameter" variability="fixed">
      <Real unit="kg" min="0.0001" max="100000.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="rig.speed" valueReference="114" description="Rig rotor speed (Paper A: 1500, 1750, 2000 rpm); the input f_grid is not used by the rig." causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0.0" max="5000.0" start="157.07963267948966"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="rig.steps_per_revolution" valueReference="24" description="Sub-steps are no longer than one revolution over this (resolves the N-pad harmonics)." causality="parameter" variability="fixed">
      <Integer min="16" max="100000" start="480"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="rim.radius" valueReference="115" description="Mean (centreline) radius R of the rim (flexible-rim model)." causality="parameter" variability="fixed">
      <Real unit="m" min="0.1" max="50.0" start="4.04"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="rim.depth" valueReference="116" description="Radial depth b of the rectangular rim section (flexible-rim model)." causality="parameter" variability="fixed">
      <Real unit="m" min="0.001" max="10.0" start="0.58"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="rim.height" valueReference="117" description="Axial height a of the rectangular rim section (flexible-rim model)." causality="parameter" variability="fixed">
      <Real unit="m" min="0.001" max="20.0" start="1.6"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="rim.density" valueReference="118" description="Density of the rim (flexible-rim model)." causality="parameter" variability="fixed">
      <Real unit="kg/m3" min="1.0" max="100000.0" start="7900.0"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="rim.E" valueReference="119" description="Young&apos;s modulus of the rim (flexible-rim model)." causality="parameter" variability="fixed">
      <Real unit="Pa" min="1000000.0" max="10000000000000.0" start="210000000000.0"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="rim.poisson" valueReference="120" description="Poisson&apos;s ratio of the rim; G = E/(2(1+nu)) (flexible-rim model)." causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="0.499" start="0.3"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="rim.shear_coefficient" valueReference="121" description="Timoshenko shear coefficient k_s of the rim section (5/6: rectangle; Cowper: 10(1+nu)/(12+11nu))." causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="10.0" start="0.8333333333333334"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="rim.elements_per_pole" valueReference="25" description="Curved-beam elements per pole pitch (internal nodes kept as DOFs); 0: automatic, the fewest giving the ring at least 52 elements (rim::RING_MIN_ELEMENTS)." causality="parameter" variability="fixed">
      <Integer min="0" max="16" start="0"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="rim.geometric_stiffening" valueReference="10" description="Second-order terms of the steady spinning state: rim hoop-tension stiffness, centrifugal pendulum of the offset poles, central magnetic pull." causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="rim.paper_k_extra" valueReference="11" description="Paper-compatibility: add Paper B&apos;s K_extra ([PaperB, eq. 7]) to every rim element (double-counts u/R; off by default)." causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="rim.structural_damping" valueReference="122" description="Stiffness-proportional structural damping coefficient beta: C_s = beta (K_rim + K_plates)." causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="1.0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="hub.mass" valueReference="123" description="Mass m_R of the hub (shaft and spider) (flexible-rim model)." causality="parameter" variability="fixed">
      <Real unit="kg" min="1.0" max="1000000000.0" start="154900.0"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="hub.J" valueReference="124" description="Polar moment of inertia J_R of the hub (flexible-rim model)." causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" max="1000000000000.0" start="1089200.0"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="pole.mass" valueReference="125" description="Mass m_p of one pole (flexible-rim model)." causality="parameter" variability="fixed">
      <Real unit="kg" min="0.0" max="10000000.0" start="1600.0"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="pole.radial_offset" valueReference="126" description="Radial distance d_p from the rim centreline to the pole&apos;s centre of mass (flexible-rim model)." causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" max="10.0" start="0.431"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="pole.face_radius" valueReference="127" description="Radius R_p of the pole face (flexible-rim model); nominal air gap = stator.radius - pole.face_radius." causality="parameter" variability="fixed">
      <Real unit="m" min="0.1" max="50.0" start="4.611"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="pole.J" valueReference="128" description="Moment of inertia J_p of one pole about its centre (axial axis) (flexible-rim model)." causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" max="100000000.0" start="49.37"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="plates.count" valueReference="26" description="Number of rim-to-spider connection plates, evenly spaced on pole nodes starting at pole 1." causality="parameter" variability="fixed">
      <Integer min="0" max="200" start="13"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="plates.k_radial" valueReference="129" description="Radial stiffness k_delta of one connection plate." causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="70500000.0"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="plates.k_tangential" valueReference="130" description="Tangential stiffness k_t of one connection plate." causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="28200000000.0"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="bearing.k" valueReference="131" description="Isotropic stiffness of the (lumped) guide bearing (flexible-rim model)." causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="3160000000.0"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="bearing.c" valueReference="132" description="Isotropic damping of the (lumped) guide bearing (flexible-rim model)." causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="10000000000000.0" start="412000000.0"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="stator.eccentricity_x" valueReference="133" description="Static eccentricity: bearing (rotor) centre offset from the stator centre, x (flexible-rim model)." causality="parameter" variability="fixed">
      <Real unit="m" min="-0.1" max="0.1" start="0.0"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="stator.eccentricity_y" valueReference="134" description="Static eccentricity: bearing (rotor) centre offset from the stator centre, y (flexible-rim model)." causality="parameter" variability="fixed">
      <Real unit="m" min="-0.1" max="0.1" start="0.0"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="magnetic.k_radial" valueReference="135" description="Radial magnetic stiffness k_m_delta per pole at excitation 1: F_r = k*gap + preload (negative: the pull grows as the gap closes)." causality="parameter" variability="fixed">
      <Real unit="N/m" min="-1000000000000.0" max="1000000000000.0" start="-16700000.0"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="magnetic.preload" valueReference="136" description="Preload factor F_pre per pole at excitation 1 (radial force at zero gap of the linear law)." causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000000.0" max="1000000000.0" start="627000.0"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="unbalance.on_pole" valueReference="12" description="Flexible-rim model: add the unbalance mass to the pole nearest unbalance.angle (at the pole centre) instead of applying the force m_u r omega^2 on the hub." causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="probe_pole" valueReference="27" description="Pole (1-based) whose displacements are output as pole.dr and pole.dalpha." causality="parameter" variability="fixed">
      <Integer min="1" max="200" start="1"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="rim.reduction" valueReference="28" description="Flexible rim: 0 = none (every ring DOF), 1 = modal (the ring on rim.modes fixed-interface modes with static correction, the hub translations, rotor lead and electrical states physical; the state holds the reduced coordinates, every pole law is evaluated on the pole displacements reconstructed from them and projected back; docs/models.md#rim-reduction)." causality="parameter" variability="fixed">
      <Enumeration declaredType="RimReduction" min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="rim.modes" valueReference="29" description="Fixed-interface ring modes kept with rim.reduction = modal (the lowest at the reference speed; the static corrections come on top)." causality="parameter" variability="fixed">
      <Integer min="1" max="1200" start="14"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
